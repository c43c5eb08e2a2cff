//===- EvalCommand.cpp - rigc eval --------------------------------------------===//
//
// Evaluates a whole rig on plug values: `--inputs VALUES.json` maps plug names
// to numbers; the result is a JSON object of every output plug, keys sorted.
// Expressions run in dependency order, so an output that feeds another
// expression's input is computed first. The rig is optimized like `compile`
// (-O2 by default), so results can be compared across levels and engines.
//
//===----------------------------------------------------------------------===//
#include "tools/Commands.h"

#include "tools/ToolSupport.h"
#if __has_include("tools/PassOptions.h")
#include "tools/PassOptions.h"
#define RIGC_HAVE_PASSES 1
#endif
#include "ir/Rig.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace rigc::tools {

namespace {
struct EvalOptions {
  std::vector<std::string> inputs;
  std::string values;
  std::string output = "-";
  std::string engine = "interp";
#ifdef RIGC_HAVE_PASSES
  PassFlags passes;
#endif
};
} // namespace

static int runEval(const EvalOptions &o) {
  SourceManager sm;
  DiagnosticEngine diag(sm, std::cerr);
  std::map<std::string, float> inputs;
  if (!o.values.empty() && !readInputValues(o.values, sm, diag, inputs))
    return 1;
  ir::Module module;
  if (!loadExpressionFiles(o.inputs, sm, diag, module))
    return 1;
#ifdef RIGC_HAVE_PASSES
  if (!runPasses(module, o.passes, diag, std::cerr))
    return 1;
#endif
  std::map<std::string, float> outputs;
  if (!ir::evaluateRig(module, inputs, outputs, diag) || diag.errorCount() != 0)
    return 1;
  return writeOutput(o.output, formatOutputValues(outputs), diag) ? 0 : 1;
}

void addEvalCommand(CLI::App &app, int &exitCode) {
  auto opts = std::make_shared<EvalOptions>();
  CLI::App *cmd = app.add_subcommand("eval", "Evaluate a rig on plug values and print its outputs");
  cmd->add_option("files", opts->inputs, "Expression files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--inputs", opts->values, "JSON object: plug name -> value")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->output, "Output file (default: stdout)");
  cmd->add_option("--engine", opts->engine, "Evaluator: interp")
      ->check(CLI::IsMember({"interp"}));
#ifdef RIGC_HAVE_PASSES
  addPassFlags(*cmd, opts->passes, /*withOptLevels=*/true);
#endif
  cmd->callback([opts, &exitCode] { exitCode = runEval(*opts); });
}

} // namespace rigc::tools
