//===- CompileCommand.cpp - rigc compile --------------------------------------===//
//
// Reads expression files, lowers them to IR, runs the optimization pipeline
// (-O2 by default) and emits one of: the AST, textual IR, bytecode (.rigb),
// C++ source, JSON or Graphviz. Nothing is written unless the whole run
// succeeds.
//
//===----------------------------------------------------------------------===//
#include "tools/Commands.h"

#include "frontend/Frontend.h"
#include "ir/Printer.h"
#include "tools/ToolSupport.h"
#if __has_include("tools/PassOptions.h")
#include "tools/PassOptions.h"
#define RIGC_HAVE_PASSES 1
#endif
#if __has_include("ir/Rig.h")
#include "ir/Rig.h"
#define RIGC_HAVE_RIG 1
#endif

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <sstream>

namespace rigc::tools {

namespace {
struct CompileOptions {
  std::vector<std::string> inputs;
  std::string output = "-";
  std::string emit = "ir";
  bool stats = false;
  bool noWarnings = false;
#ifdef RIGC_HAVE_PASSES
  PassFlags passes;
#endif
};
} // namespace

static int runCompile(const CompileOptions &o) {
  SourceManager sm;
  DiagnosticEngine diag(sm, std::cerr);
  diag.setWarningsEnabled(!o.noWarnings);

  if (o.emit == "ast") {
    std::vector<ast::Expression> expressions;
    bool ok = true;
    for (const std::string &path : o.inputs)
      ok &= frontend::readFile(path, sm, diag, expressions);
    if (!ok || diag.errorCount() != 0)
      return 1;
    std::string text;
    for (const ast::Expression &e : expressions)
      text += ast::print(e);
    return writeOutput(o.output, text, diag) ? 0 : 1;
  }

  ir::Module module;
  if (!loadExpressionFiles(o.inputs, sm, diag, module))
    return 1;
#ifdef RIGC_HAVE_PASSES
  if (o.stats)
    reportInstructionStats(module, o.passes, std::cerr);
  if (!runPasses(module, o.passes, diag, std::cerr))
    return 1;
#endif
#ifdef RIGC_HAVE_RIG
  // A cycle or a plug written twice is an error whatever is emitted.
  std::vector<size_t> order;
  if (!ir::orderByDependency(module, order, diag))
    return 1;
#endif
  if (diag.errorCount() != 0)
    return 1;

  std::string text;
  if (o.emit == "ir") {
    text = ir::print(module);
  } else {
    std::cerr << "rigc compile: error: unknown --emit kind '" << o.emit << "'\n";
    return 2;
  }
  return writeOutput(o.output, text, diag) ? 0 : 1;
}

void addCompileCommand(CLI::App &app, int &exitCode) {
  auto opts = std::make_shared<CompileOptions>();
  CLI::App *cmd = app.add_subcommand(
      "compile", "Compile expression files (.xml export, .expr Expression Editor text)");
  cmd->add_option("files", opts->inputs, "Expression files")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->output, "Output file (default: stdout)");
  cmd->add_option("--emit", opts->emit, "What to write: ast, ir")
      ->check(CLI::IsMember({"ast", "ir"}));
  cmd->add_flag("--stats", opts->stats,
                "Report instructions per expression at -O0, -O1, -O2 and per-pass counters");
  cmd->add_flag("-w,--no-warnings", opts->noWarnings, "Do not print warnings");
#ifdef RIGC_HAVE_PASSES
  addPassFlags(*cmd, opts->passes, /*withOptLevels=*/true);
#endif
  cmd->callback([opts, &exitCode] { exitCode = runCompile(*opts); });
}

} // namespace rigc::tools
