//===- PassOptions.cpp - pass flags, pipeline selection, --stats report -----===//
//
// Glue between CLI11 and the pass manager: the flags of PassOptions.h, the
// pipeline they select, `--print-passes`, and the instruction-count report.
// Help text and the list of names come from passes/PassRegistry.def.
//
//===----------------------------------------------------------------------===//
#include "tools/PassOptions.h"

#include "passes/Pass.h"

#include <CLI/CLI.hpp>

#include <iomanip>
#include <ostream>
#include <sstream>

namespace rigc::tools {

void addPassFlags(CLI::App &cmd, PassFlags &flags, bool withOptLevels) {
  flags.defaultToO2 = withOptLevels;
  std::string names;
  for (const passes::PassInfo &p : passes::registeredPasses())
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  passes::Instrumentation &in = flags.instrumentation;

  cmd.add_option("--passes", flags.passes, "Run exactly these passes, in order: " + names)
      ->delimiter(',')
      ->type_name("A,B,...");
  cmd.add_option("-O", flags.optLevel,
                 withOptLevels ? "Optimization level: -O0 lowering only, -O1 the seed talk's "
                                 "passes, -O2 everything (default)"
                               : "Run the pipeline of an optimization level (-O0, -O1, -O2)")
      ->check(CLI::Range(0, 2))
      ->type_name("N");
  cmd.add_flag("--strict-fp", flags.strictFp,
               "Only rewrites exact for every input (no x*0 -> 0, no reassociation)");
  cmd.add_option("--print-before", in.printBefore, "Dump the IR before these passes")
      ->delimiter(',')->type_name("P,Q");
  cmd.add_option("--print-after", in.printAfter, "Dump the IR after these passes")
      ->delimiter(',')->type_name("P,Q");
  cmd.add_flag("--print-before-all", in.printBeforeAll, "Dump the IR before every pass");
  cmd.add_flag("--print-after-all", in.printAfterAll, "Dump the IR after every pass");
  cmd.add_flag("--print-changed", in.printChanged, "Dump the IR after each pass that changed it");
  cmd.add_flag("--verify-each", in.verifyEach, "Verify the IR after every pass");
  cmd.add_flag("--debug-pass-manager", in.debugPassManager, "Print each pass as it runs");
  cmd.add_flag("--time-passes", in.timePasses, "Print the time each pass took");
  if (!cmd.get_option_no_throw("--stats"))
    cmd.add_flag("--stats", in.stats, "Print per-pass statistics (rewrites counted)");
  cmd.add_option("--dump-dir", in.dumpDir, "Write the IR after every pass to DIR/NN-PASS.rir")
      ->type_name("DIR");
  cmd.add_option("--filter", flags.filter,
                 "Narrow the dumps (--print-*, --dump-dir) and --emit=ir|ast|dot to the "
                 "expressions whose name or an output plug matches a glob (* ? [...])")
      ->type_name("GLOB,...");
}

bool hasFilteredDumps(const passes::Instrumentation &in) {
  return !in.printBefore.empty() || !in.printAfter.empty() || in.printBeforeAll ||
         in.printAfterAll || in.printChanged || !in.dumpDir.empty();
}

std::string checkPassFlags(PassFlags &flags, bool emitNarrowed) {
  if (!flags.passes.empty() && flags.optLevel >= 0)
    return "give either -O" + std::to_string(flags.optLevel) + " or --passes, not both";
  passes::PassManager pm(passes::PassOptions{flags.strictFp}, flags.instrumentation);
  std::string error;
  if (!pm.addPasses(selectedPipeline(flags), error) || !pm.validateInstrumentation(error))
    return error;
  if (!flags.filter.empty() && !flags.instrumentation.filter.parse(flags.filter, error))
    return error;
  if (!flags.instrumentation.filter.empty() && !emitNarrowed &&
      !hasFilteredDumps(flags.instrumentation))
    return "--filter narrows the dumps (--print-before/after..., --print-changed, --dump-dir)" +
           std::string(" and compile's --emit=ir|ast|dot; nothing here to narrow");
  return "";
}

std::vector<std::string> selectedPipeline(const PassFlags &flags) {
  if (!flags.passes.empty())
    return flags.passes;
  if (flags.optLevel >= 0)
    return passes::pipelineForLevel(flags.optLevel, flags.strictFp);
  if (flags.defaultToO2)
    return passes::pipelineForLevel(2, flags.strictFp);
  return {};
}

void warnUnmatchedFilter(const PassFlags &flags, DiagnosticEngine &diag) {
  diag.warning(Warning::UnmatchedFilter, SourceLoc{},
               "--filter='" + flags.filter + "' matches no expression name or output plug");
}

static void warnIfFilterMatchesNothing(const ir::Module &m, const PassFlags &flags,
                                       DiagnosticEngine &diag) {
  const NameFilter &filter = flags.instrumentation.filter;
  if (filter.empty())
    return;
  for (const ir::Function &f : m.functions)
    if (passes::selectedBy(filter, f))
      return;
  warnUnmatchedFilter(flags, diag);
}

bool runPasses(ir::Module &m, const PassFlags &flags, DiagnosticEngine &diag, std::ostream &dumps) {
  if (!flags.passes.empty() && flags.optLevel >= 0) {
    diag.errorInFile("", "give either -O" + std::to_string(flags.optLevel) +
                             " or --passes, not both");
    return false;
  }
  warnIfFilterMatchesNothing(m, flags, diag);
  passes::PassManager pm(passes::PassOptions{flags.strictFp}, flags.instrumentation);
  std::string error;
  if (!pm.addPasses(selectedPipeline(flags), error) || !pm.validateInstrumentation(error)) {
    diag.errorInFile("", error);
    return false;
  }
  return pm.run(m, diag, dumps);
}

void reportPassWarnings(ir::Module &partial, const PassFlags &flags, DiagnosticEngine &diag) {
  if (partial.functions.empty() || diag.stopped())
    return;
  passes::PassManager pm(passes::PassOptions{flags.strictFp});
  std::string error;
  if (!pm.addPasses(selectedPipeline(flags), error))
    return;
  // The errors were reported; the passes add only their warnings.
  std::ostringstream discard;
  diag.setErrorsMuted(true);
  pm.run(partial, diag, discard);
  diag.setErrorsMuted(false);
}

void printPassList(std::ostream &os) {
  os << "Passes (--passes=a,b,c; numeric contract in brackets, see docs/passes.md):\n";
  size_t width = 0;
  for (const passes::PassInfo &p : passes::registeredPasses())
    width = std::max(width, std::string_view(p.name).size());
  for (const passes::PassInfo &p : passes::registeredPasses()) {
    std::unique_ptr<passes::Pass> pass = passes::createPass(p.name);
    os << "  " << std::left << std::setw(static_cast<int>(width) + 2) << p.name << p.description
       << " [" << passes::spelling(pass->contract()) << "]\n";
  }
  os << std::right;
  os << "Pipelines:\n";
  for (int level = 0; level <= 2; ++level) {
    os << "  -O" << level << ":";
    for (const std::string &name : passes::pipelineForLevel(level, false))
      os << " " << name;
    os << "\n";
  }
  os << "  -O2 --strict-fp:";
  for (const std::string &name : passes::pipelineForLevel(2, true))
    os << " " << name;
  os << "\n";
}

void reportInstructionStats(const ir::Module &lowered, const PassFlags &flags, std::ostream &os) {
  // Warnings were (or will be) reported by the real run; these copies are
  // silent. A failing pass here only leaves that level's count as it stood.
  SourceManager sm;
  std::ostringstream discard;
  DiagnosticEngine quiet(sm, discard);
  quiet.setWarningsEnabled(false);

  std::vector<ir::Module> levels(3, lowered);
  for (int level = 0; level <= 2; ++level) {
    passes::PassManager pm(passes::PassOptions{flags.strictFp});
    std::string error;
    pm.addPasses(passes::pipelineForLevel(level, flags.strictFp), error);
    pm.run(levels[level], quiet, discard);
  }

  size_t width = 10;
  for (const ir::Function &f : lowered.functions)
    width = std::max(width, f.name.size());
  os << std::left << std::setw(static_cast<int>(width)) << "expression" << std::right
     << "    -O0    -O1    -O2\n";
  double sums[3] = {0, 0, 0};
  for (size_t i = 0; i < lowered.functions.size(); ++i) {
    os << std::left << std::setw(static_cast<int>(width)) << lowered.functions[i].name
       << std::right;
    for (int level = 0; level <= 2; ++level) {
      unsigned n = levels[level].functions[i].countOperations();
      sums[level] += n;
      os << std::setw(7) << n;
    }
    os << "\n";
  }
  size_t count = lowered.functions.size();
  os << std::left << std::setw(static_cast<int>(width)) << "average" << std::right << std::fixed
     << std::setprecision(2);
  for (double sum : sums)
    os << std::setw(7) << (count ? sum / static_cast<double>(count) : 0.0);
  os << "\n" << std::defaultfloat << std::setprecision(6);

  // The per-pass counters of the pipeline this run uses.
  std::vector<std::string> pipeline = selectedPipeline(flags);
  passes::PassManager pm(passes::PassOptions{flags.strictFp});
  std::string error;
  if (pm.addPasses(pipeline, error)) {
    ir::Module copy = lowered;
    pm.run(copy, quiet, discard);
    pm.printStatistics(os);
  }
}

} // namespace rigc::tools
