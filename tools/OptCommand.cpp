//===- OptCommand.cpp - rigc opt: passes over textual IR ----------------------===//
//
// Like LLVM's opt: reads textual IR, verifies it, runs exactly the passes it
// is given (none by default) and prints the result. Every dump flag of the
// pass manager works here, so a pass can be studied on a hand-written case.
//
//===----------------------------------------------------------------------===//
#include "tools/Commands.h"

#include "ir/Parser.h"
#include "ir/Printer.h"
#include "ir/Verifier.h"
#include "tools/DiagnosticFlags.h"
#include "tools/PassOptions.h"
#include "tools/ToolSupport.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <sstream>

namespace rigc::tools {

namespace {
struct OptOptions {
  std::string input;
  std::string output = "-";
  bool printPasses = false;
  PassFlags passes;
  DiagnosticFlags diagnostics;
};

const char *const kCommand = "rigc opt";
} // namespace

static int runOpt(OptOptions &o) {
  SourceManager sm;
  DiagnosticEngine diag(sm, std::cerr);
  if (!applyDiagnosticFlags(o.diagnostics, diag, kCommand))
    return 2;
  OutputSet outputs;
  if (o.printPasses) {
    std::ostringstream list;
    printPassList(list);
    outputs.add(o.output, list.str());
    return outputs.commit(diag) ? 0 : 1;
  }
  if (o.input.empty())
    return usageError(diag, kCommand, "no input file (give FILE.rir, or --print-passes)");
  if (std::string error = checkPassFlags(o.passes); !error.empty())
    return usageError(diag, kCommand, error);
  o.passes.instrumentation.outputs = &outputs;
  std::string error;
  uint32_t id = sm.addFile(o.input, error);
  if (id == 0) {
    diag.errorInFile(o.input, error);
    return 1;
  }
  ir::Module module;
  if (!ir::parseModule(id, sm, diag, module) || !ir::verify(module, diag))
    return 1;
  if (!runPasses(module, o.passes, diag, std::cerr))
    return 1;
  if (diag.errorCount() != 0)
    return 1;
  outputs.add(o.output, ir::print(module));
  return outputs.commit(diag) ? 0 : 1;
}

void addOptCommand(CLI::App &app, int &exitCode) {
  auto opts = std::make_shared<OptOptions>();
  CLI::App *cmd = app.add_subcommand(
      "opt", "Parse and verify textual IR, run the passes given (none by default), print it");
  cmd->add_option("file", opts->input, "Textual IR file (.rir)");
  cmd->add_option("-o,--output", opts->output, "Output file (default: stdout)");
  cmd->add_flag("--print-passes", opts->printPasses, "List every pass with its description");
  addPassFlags(*cmd, opts->passes, /*withOptLevels=*/false);
  addDiagnosticFlags(*cmd, opts->diagnostics);
  cmd->callback([opts, &exitCode] { exitCode = runOpt(*opts); });
}

} // namespace rigc::tools
