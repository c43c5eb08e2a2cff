//===- PassOptions.h - the pass flags every rigc subcommand shares ----------===//
//
// `rigc compile`, `rigc eval` and `rigc opt` take the same pass and dump flags
// (see passes/PassManager.h for what each dump flag prints):
//
//   --passes=a,b,c       run exactly these passes (names from --print-passes)
//   -O0 / -O1 / -O2      a pipeline (compile and eval default to -O2; opt
//                        runs nothing unless given -O<n> or --passes)
//   --strict-fp          only rewrites exact for every input (no x*0 -> 0, no
//                        reassociation)
//   --print-before=P,Q --print-after=P,Q --print-before-all --print-after-all
//   --print-changed --verify-each --debug-pass-manager --time-passes --stats
//   --dump-dir=DIR
//
// `--passes` and `-O<n>` together are a usage error: the pipeline would be
// ambiguous. Unknown pass names are errors that suggest a close name.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"
#include "passes/PassManager.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rigc::tools {

struct PassFlags {
  std::vector<std::string> passes; ///< --passes, split at commas
  int optLevel = -1;               ///< -O<n>; -1 when not given
  bool defaultToO2 = false;        ///< compile and eval: no flags means -O2
  bool strictFp = false;
  passes::Instrumentation instrumentation;
};

/// Adds the flags above to `cmd`. With `withOptLevels` (compile, eval) the
/// default pipeline is -O2; without (opt) nothing runs by default, though
/// -O<n> is still accepted. A `--stats` flag the command already defines is
/// left alone (compile's --stats reports instruction counts and the
/// counters itself, through reportInstructionStats).
void addPassFlags(CLI::App &cmd, PassFlags &flags, bool withOptLevels);

/// The pass names the flags select, in order (empty: run nothing).
std::vector<std::string> selectedPipeline(const PassFlags &flags);

/// Runs the selected pipeline over `m` with the flags' instrumentation.
/// Errors (unknown pass, --passes with -O, a failed verify) go to `diag`;
/// dumps, timing and statistics to `dumps`. Returns false on error.
bool runPasses(ir::Module &m, const PassFlags &flags, DiagnosticEngine &diag, std::ostream &dumps);

/// `rigc opt --print-passes`: every pass with its description and numeric
/// contract, then the pipelines.
void printPassList(std::ostream &os);

/// `rigc compile --stats`: runs -O0, -O1 and -O2 (honouring --strict-fp) on
/// copies of `lowered` and prints instructions per expression at each level
/// (ir::Function::countOperations) with the averages, then the per-pass
/// statistics of the pipeline the flags select. Never changes `lowered`.
void reportInstructionStats(const ir::Module &lowered, const PassFlags &flags, std::ostream &os);

} // namespace rigc::tools
