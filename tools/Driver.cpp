//===- Driver.cpp - build the CLI11 app, run one command, catch the rest ------===//
#include "tools/Driver.h"

#include "rigc/Format.h"
#include "support/OutputFiles.h"
#include "tools/Commands.h"
#include "tools/InspectLauncher.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <iterator>
#include <iostream>
#include <new>

#ifndef RIGC_VERSION
#define RIGC_VERSION "0.0.0"
#endif

namespace rigc::tools {

namespace {

/// Help and version text go through std::cout; a full disk or a closed pipe
/// there is an error too (the outputs themselves report their own).
int checkedExit(int exitCode) {
  if (!std::cout.flush()) {
    std::cerr << "rigc: error: cannot write to standard output\n";
    return 1;
  }
  return exitCode;
}

/// rigc's commands. `inspect` is the launcher: rigc-inspect defines its options.
constexpr Command kRigcCommands[] = {{"compile", addCompileCommand},
                                     {"opt", addOptCommand},
                                     {"eval", addEvalCommand},
                                     {"disasm", addDisasmCommand},
                                     {"pose", addPoseCommand},
                                     {"character", addCharacterCommand},
                                     {"inspect", addInspectLauncher}};

/// Parses and runs; CLI11's own outcomes (help, version, usage errors) are
/// handled here, anything else propagates to runCommandLine's handler.
int parseAndRun(const std::vector<std::string> &args, std::span<const Command> commands) {
  CLI::App app{"rigc: compiles Maya rig expressions into compact bytecode or C++ for a game "
               "engine's runtime"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("rigc ") + RIGC_VERSION +
                                        "\nwrites .rigb bytecode format version " +
                                        std::to_string(format::kVersion));
  int exitCode = 0;
  // When the first argument names a command only that one is built: building
  // all seven takes about 0.3 ms (CLI11 checks each new option's names against
  // the others), most of an in-process run in the corruption test and the
  // whole-command fuzz target. Anything else (--help, --version, a typo)
  // gets the whole app, so its help and errors list every command.
  const auto named = std::find_if(commands.begin(), commands.end(), [&](const Command &c) {
    return args.size() > 1 && args[1] == c.name;
  });
  for (const Command &c : commands)
    if (named == commands.end() || &*named == &c)
      c.add(app, exitCode);
  std::vector<char *> argv;
  for (const std::string &arg : args)
    argv.push_back(const_cast<char *>(arg.c_str())); // CLI11 only reads them
  argv.push_back(nullptr);
  try {
    app.parse(static_cast<int>(args.size()), argv.data());
  } catch (const CLI::CallForHelp &e) {
    return checkedExit(app.exit(e));
  } catch (const CLI::CallForAllHelp &e) {
    return checkedExit(app.exit(e));
  } catch (const CLI::CallForVersion &e) {
    return checkedExit(app.exit(e));
  } catch (const CLI::ParseError &e) {
    app.exit(e);
    return 2;
  }
  return checkedExit(exitCode);
}

/// Points std::cout and std::cerr at other buffers until destroyed.
class RedirectStandardStreams {
public:
  RedirectStandardStreams(std::ostream &out, std::ostream &err)
      : out_(std::cout.rdbuf(out.rdbuf())), err_(std::cerr.rdbuf(err.rdbuf())) {
    setStandardStreamsRedirected(true); // the outputs staged for stdout too
  }
  ~RedirectStandardStreams() {
    setStandardStreamsRedirected(false);
    std::cout.flush();
    std::cerr.flush();
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
    std::cout.clear();
    std::cerr.clear();
  }
  RedirectStandardStreams(const RedirectStandardStreams &) = delete;
  RedirectStandardStreams &operator=(const RedirectStandardStreams &) = delete;

private:
  std::streambuf *out_, *err_;
};

std::atomic<unsigned long> escapedExceptions{0};

} // namespace

unsigned long escapedExceptionCount() { return escapedExceptions.load(); }

int runReportingExceptions(const std::function<int()> &body) {
  // The last line of defence: every input error is diagnosed where it is
  // found, so reaching a handler here is a bug; say so and fail cleanly
  // instead of terminating (exit 134 and a core file in a build farm).
  try {
    return body();
  } catch (const std::bad_alloc &) {
    std::cerr << "rigc: error: out of memory\n";
  } catch (const std::exception &e) {
    std::cerr << "rigc: error: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "rigc: error: internal error: an unknown exception\n";
  }
  ++escapedExceptions;
  return 1;
}

int runCommandLine(const std::vector<std::string> &args, std::span<const Command> commands) {
  return runReportingExceptions([&] { return parseAndRun(args, commands); });
}

int runCommandLine(const std::vector<std::string> &args) {
  // rigc-inspect's arguments go to it as given: its CLI11 app parses them.
  if (args.size() > 1 && args[1] == "inspect")
    return runReportingExceptions([&] { return execInspectServer(args); });
  return runCommandLine(args, kRigcCommands);
}

int runCommandLine(const std::vector<std::string> &args, std::ostream &out, std::ostream &err) {
  RedirectStandardStreams redirect(out, err);
  return runCommandLine(args);
}

} // namespace rigc::tools
