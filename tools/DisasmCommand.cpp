//===- DisasmCommand.cpp - rigc disasm ----------------------------------------===//
//
// `rigc disasm FILE.rigb [-o OUT]`: the verified file as readable text
// (backend/Disassembler.h). A file the runtime verifier refuses gets the
// verifier's error code and message and exit status 1, and no output.
//
//===----------------------------------------------------------------------===//
#include "tools/Commands.h"

#include "backend/Disassembler.h"
#include "tools/DiagnosticFlags.h"
#include "tools/EngineRunner.h"
#include "tools/ToolSupport.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace rigc::tools {

namespace {
struct DisasmOptions {
  std::string input;
  std::string output = "-";
  DiagnosticFlags diagnostics;
};

int runDisasm(const DisasmOptions &o) {
  SourceManager sm;
  DiagnosticEngine diag(sm, std::cerr);
  if (!applyDiagnosticFlags(o.diagnostics, diag, "rigc disasm"))
    return 2;
  std::vector<uint8_t> bytes;
  if (!readBinaryFile(o.input, bytes, diag))
    return 1;
  std::string text;
  LoadStatus status;
  if (!backend::disassemble(bytes, text, status)) {
    diag.errorInFile(o.input, std::string("invalid .rigb (") + loadErrorName(status.error) +
                                  "): " + status.message);
    return 1;
  }
  OutputSet outputs;
  outputs.addInput(o.input);
  outputs.add(o.output, text);
  return outputs.commit(diag) ? 0 : 1;
}
} // namespace

void addDisasmCommand(CLI::App &app, int &exitCode) {
  auto opts = std::make_shared<DisasmOptions>();
  CLI::App *cmd = app.add_subcommand("disasm", "Print a compiled rig (.rigb) as readable text");
  cmd->add_option("file", opts->input, "The .rigb file")->required();
  cmd->add_option("-o,--output", opts->output, "Output file (default: stdout)");
  addDiagnosticFlags(*cmd, opts->diagnostics);
  cmd->callback([opts, &exitCode] { exitCode = runDisasm(*opts); });
}

} // namespace rigc::tools
