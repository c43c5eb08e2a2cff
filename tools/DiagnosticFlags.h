//===- DiagnosticFlags.h - the diagnostic flags every rigc subcommand takes -===//
//
//   --color=auto|always|never   color on a terminal (auto, the default: when
//                               stderr is a terminal, TERM is not "dumb" and
//                               NO_COLOR is unset or empty); -fcolor-diagnostics
//                               and -fno-color-diagnostics are clang's spellings
//   -WNAME / -Wno-NAME          turn one warning on / off (support/Warnings.def)
//   -Wall                       turn every warning on
//   -Werror / -Werror=NAME      warnings (or one) become errors: exit 1, no output
//   -Wno-error=NAME             keep NAME a warning under -Werror
//   -w, --no-warnings           print no warning at all
//   -ferror-limit=N             stop after N errors (default 20; 0: no limit)
//
// -W flags apply in the order given (`-Wall -Wno-division` has division off);
// -w wins over all of them. An unknown -W name is a warning, as in clang; a
// malformed -f flag is a usage error.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "support/Diagnostics.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rigc::tools {

/// What `-ferror-limit` is without the flag (clang's default).
constexpr unsigned kDefaultErrorLimit = 20;

struct DiagnosticFlags {
  std::string color = "auto";
  std::vector<std::string> warnings; ///< each -W value, in order ("all", "no-division", ...)
  bool noWarnings = false;           ///< -w
  std::vector<std::string> features; ///< each -f value ("error-limit=5", ...)
};

/// Adds the flags above to `cmd`, and a help footer listing every warning.
void addDiagnosticFlags(CLI::App &cmd, DiagnosticFlags &flags);

/// Configures `diag` from the flags. A malformed flag is a usage error: it is
/// printed as `command: error: ...` and the result is false (exit 2).
bool applyDiagnosticFlags(const DiagnosticFlags &flags, DiagnosticEngine &diag,
                          const std::string &command);

/// Prints `command: error: message` (command is "rigc compile", ...) and
/// returns 2, the exit status of a usage error.
int usageError(DiagnosticEngine &diag, const std::string &command, const std::string &message);

/// The warnings as the help footer and docs/diagnostics.md list them.
std::string warningHelp();

} // namespace rigc::tools
