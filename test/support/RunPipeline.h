// Runs an optimization level over a module, as `rigc compile -O<level>` does,
// for tests that compare results across levels.
#pragma once

#include "passes/PassManager.h"

#include <sstream>
#include <string>

namespace rigc::testing {

inline bool runLevel(ir::Module &m, int level, std::string &errors, bool strictFp = false) {
  passes::PassOptions options;
  options.strictFp = strictFp;
  passes::PassManager pm(options);
  if (!pm.addPasses(passes::pipelineForLevel(level, strictFp), errors))
    return false;
  SourceManager sm;
  std::ostringstream diagText, dumps;
  DiagnosticEngine diag(sm, diagText);
  diag.setWarningsEnabled(false);
  bool ok = pm.run(m, diag, dumps);
  errors += diagText.str();
  return ok && diag.errorCount() == 0;
}

} // namespace rigc::testing
