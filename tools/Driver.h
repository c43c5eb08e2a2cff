//===- Driver.h - the rigc command line as a function -------------------------===//
//
// What `rigc` does with its arguments, callable in process: main() is this
// function on the process's argv, and tests run thousands of command lines
// through it (test/unit/tools) without spawning a process each. It builds the
// CLI11 app with every subcommand, parses, runs the chosen command, and turns
// anything a command did not handle (a std::exception, std::bad_alloc, any
// other throw) into `rigc: error: ...` and exit status 1, so no input ends a
// command with an uncaught exception or an abort.
//
// Exit codes: 0 success, 1 input errors (diagnosed on stderr), 2 usage errors.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <functional>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rigc::tools {

/// A subcommand's name and the function that adds it to the app (tools/Commands.h).
struct Command {
  const char *name;
  void (*add)(CLI::App &app, int &exitCode);
};

/// Runs `body` and returns what it returns; an exception it lets out becomes
/// `rigc: error: ...` on std::cerr and exit status 1 (std::bad_alloc: "out
/// of memory"; another std::exception: "internal error: <what()>"; anything
/// else: "internal error: an unknown exception"). runCommandLine's handler.
int runReportingExceptions(const std::function<int()> &body);

/// How many exceptions runReportingExceptions has caught in this process: a
/// bug each, so the whole-command fuzz target checks that it stays 0 (the
/// message text alone could be mimicked by an input echoed in a diagnostic).
unsigned long escapedExceptionCount();

/// Runs `rigc args[1] args[2] ...` (args[0] is the program name) and returns
/// its exit status. Output goes to std::cout, diagnostics to std::cerr.
/// `rigc inspect ...` replaces the process with rigc-inspect (tools/InspectLauncher.h).
int runCommandLine(const std::vector<std::string> &args);

/// runCommandLine with `commands` in place of rigc's: rigc-inspect's main()
/// runs `rigc inspect ...` through it with the inspect command alone.
int runCommandLine(const std::vector<std::string> &args, std::span<const Command> commands);

/// The same with std::cout and std::cerr redirected to `out` and `err` for
/// the call (restored afterwards, also on an exception). For in-process
/// tests: it swaps the process-wide streams, so it is not thread-safe, and
/// output written with stdio (`--stats` tables) is not redirected.
int runCommandLine(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

} // namespace rigc::tools
