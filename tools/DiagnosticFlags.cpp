//===- DiagnosticFlags.cpp - --color, -W, -w, -ferror-limit ------------------===//
//
// Glue between CLI11 and the DiagnosticEngine; see DiagnosticFlags.h. The
// warning names, defaults and descriptions come from support/Warnings.def.
//
//===----------------------------------------------------------------------===//
#include "tools/DiagnosticFlags.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <unistd.h>

namespace rigc::tools {

std::string warningHelp() {
  std::ostringstream os;
  os << "Warnings (-WNAME turns one on, -Wno-NAME off, -Wall all; -Werror makes them errors):\n";
  size_t width = 0;
  for (const WarningInfo &w : warningTable())
    width = std::max(width, std::string_view(w.name).size());
  for (const WarningInfo &w : warningTable())
    os << "  " << std::left << std::setw(static_cast<int>(width) + 2) << w.name
       << (w.onByDefault ? "on   " : "off  ") << w.description << "\n";
  return os.str();
}

void addDiagnosticFlags(CLI::App &cmd, DiagnosticFlags &flags) {
  cmd.add_option("--color", flags.color,
                 "Color diagnostics: auto (default: when stderr is a terminal and NO_COLOR is "
                 "not set), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  cmd.add_option("-W", flags.warnings,
                 "-WNAME / -Wno-NAME: turn warning NAME on / off; -Wall: every warning; "
                 "-Werror: warnings are errors (-Werror=NAME, -Wno-error=NAME for one)")
      ->allow_extra_args(false)
      ->type_name("NAME");
  cmd.add_flag("-w,--no-warnings", flags.noWarnings, "Print no warnings");
  cmd.add_option("-f", flags.features,
                 "-ferror-limit=N: stop after N errors (default 20, 0: no limit); "
                 "-fcolor-diagnostics, -fno-color-diagnostics: --color=always, never")
      ->allow_extra_args(false)
      ->type_name("FLAG");
  cmd.footer(warningHelp());
}

namespace {

bool colorWanted(const std::string &mode) {
  if (mode == "always")
    return true;
  if (mode == "never")
    return false;
  const char *noColor = std::getenv("NO_COLOR"); // https://no-color.org
  const char *term = std::getenv("TERM");
  return isatty(STDERR_FILENO) && !(noColor && *noColor) &&
         !(term && std::string_view(term) == "dumb");
}

/// -W values: "all", "error", "error=NAME", "no-error=NAME", "NAME", "no-NAME".
/// An unknown name adds its warning to `unknown`, reported once every flag
/// is applied (so that -Werror after it still counts).
void applyWarningFlag(const std::string &value, DiagnosticEngine &diag,
                      std::vector<std::string> &unknown) {
  if (value == "all") {
    for (const WarningInfo &w : warningTable())
      diag.setWarningEnabled(w.id, true);
    return;
  }
  if (value == "error" || value == "no-error") {
    diag.setWarningsAsErrors(value == "error");
    return;
  }
  std::string_view name = value;
  bool negated = false, error = false;
  if (name.substr(0, 9) == "no-error=") {
    name.remove_prefix(9);
    negated = error = true;
  } else if (name.substr(0, 6) == "error=") {
    name.remove_prefix(6);
    error = true;
  } else if (name.substr(0, 3) == "no-") {
    name.remove_prefix(3);
    negated = true;
  }
  const WarningInfo *w = findWarning(name);
  if (!w) {
    // As in clang: a flag from a newer rigc should not break a build.
    std::string message = "unknown warning option '-W" + value + "'";
    const WarningInfo *best = nullptr;
    unsigned bestDistance = 3;
    for (const WarningInfo &candidate : warningTable())
      if (unsigned d = editDistance(name, candidate.name); d < bestDistance) {
        bestDistance = d;
        best = &candidate;
      }
    if (best)
      message += "; did you mean '-W" + value.substr(0, value.size() - name.size()) + best->name +
                 "'?";
    unknown.push_back(message);
    return;
  }
  if (error)
    diag.setWarningAsError(w->id, !negated);
  else
    diag.setWarningEnabled(w->id, !negated);
}

bool parseCount(std::string_view text, unsigned &value) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != text.npos)
    return false;
  value = static_cast<unsigned>(std::stoul(std::string(text)));
  return true;
}

} // namespace

int usageError(DiagnosticEngine &diag, const std::string &command, const std::string &message) {
  diag.errorInFile(command, message);
  return 2;
}

bool applyDiagnosticFlags(const DiagnosticFlags &flags, DiagnosticEngine &diag,
                          const std::string &command) {
  std::string color = flags.color;
  unsigned errorLimit = kDefaultErrorLimit;
  std::string bad;
  for (const std::string &f : flags.features) {
    std::string_view v = f;
    if (v.substr(0, 12) == "error-limit=") {
      if (!parseCount(v.substr(12), errorLimit))
        bad = "-f" + f + ": the error limit is a count (0 for no limit)";
    } else if (v == "color-diagnostics") {
      color = "always";
    } else if (v == "no-color-diagnostics") {
      color = "never";
    } else {
      bad = "unknown flag '-f" + f +
            "' (rigc knows -ferror-limit=N, -fcolor-diagnostics, -fno-color-diagnostics)";
    }
  }
  diag.setColor(colorWanted(color));
  diag.setErrorLimit(errorLimit);
  if (!bad.empty()) {
    usageError(diag, command, bad);
    return false;
  }
  diag.setWarningsEnabled(!flags.noWarnings);
  std::vector<std::string> unknown;
  for (const std::string &w : flags.warnings)
    applyWarningFlag(w, diag, unknown);
  for (const std::string &message : unknown)
    diag.warning(Warning::UnknownWarningOption, SourceLoc{}, message);
  return true;
}

} // namespace rigc::tools
