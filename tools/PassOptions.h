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
//   --filter=GLOB,...    narrow every dump (and compile's --emit=ir|ast|dot)
//                        to the expressions whose name or an output plug
//                        matches (support/NameFilter.h)
//
// `--passes` and `-O<n>` together are a usage error: the pipeline would be
// ambiguous. Unknown pass names are usage errors that suggest a close name;
// so is --filter with nothing to narrow. checkPassFlags finds them all before
// any input is read.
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
  std::string filter;              ///< --filter, as given
  passes::Instrumentation instrumentation;
};

/// Adds the flags above to `cmd`. With `withOptLevels` (compile, eval) the
/// default pipeline is -O2; without (opt) nothing runs by default, though
/// -O<n> is still accepted. A `--stats` flag the command already defines is
/// left alone (compile's --stats reports instruction counts and the
/// counters itself, through reportInstructionStats).
void addPassFlags(CLI::App &cmd, PassFlags &flags, bool withOptLevels);

/// The usage errors of the flags (see above), as a message; "" when there is
/// none. Parses --filter into instrumentation.filter. `emitNarrowed`: the
/// command's output is one --filter narrows (compile --emit=ir|ast|dot).
std::string checkPassFlags(PassFlags &flags, bool emitNarrowed = false);

/// warning: --filter='...' matches no expression name or output plug [-Wunmatched-filter]
void warnUnmatchedFilter(const PassFlags &flags, DiagnosticEngine &diag);

/// Does any flag ask for a dump --filter narrows?
bool hasFilteredDumps(const passes::Instrumentation &in);

/// The pass names the flags select, in order (empty: run nothing).
std::vector<std::string> selectedPipeline(const PassFlags &flags);

/// Runs the selected pipeline over `m` with the flags' instrumentation
/// (checked by checkPassFlags first). Errors (a failed verify) go to `diag`;
/// dumps, timing and statistics to `dumps`. Returns false on error. A
/// --filter that selects nothing in `m` is warned about (-Wunmatched-filter).
bool runPasses(ir::Module &m, const PassFlags &flags, DiagnosticEngine &diag, std::ostream &dumps);

/// For a run that already failed: the selected pipeline over the functions
/// of `partial` (those that did lower), with no dumps, only so that the
/// passes' warnings are printed beside the errors.
void reportPassWarnings(ir::Module &partial, const PassFlags &flags, DiagnosticEngine &diag);

/// `rigc opt --print-passes`: every pass with its description and numeric
/// contract, then the pipelines.
void printPassList(std::ostream &os);

/// `rigc compile --stats`: runs -O0, -O1 and -O2 (honouring --strict-fp) on
/// copies of `lowered` and prints instructions per expression at each level
/// (ir::Function::countOperations) with the averages, then the per-pass
/// statistics of the pipeline the flags select. Never changes `lowered`.
void reportInstructionStats(const ir::Module &lowered, const PassFlags &flags, std::ostream &os);

} // namespace rigc::tools
