//===- rigc.cpp - the rigc command ------------------------------------------===//
//
//   rigc compile FILE...     expressions -> bytecode, C++, IR, JSON, Graphviz
//   rigc opt FILE.rir        run passes over textual IR, like LLVM's opt
//   rigc eval FILE...        evaluate a rig on plug values
//   rigc disasm FILE.rigb    compiled rig as readable text
//   rigc pose RIG.json       pose a character: animation matrices in, render pose out
//
// Exit codes: 0 success, 1 input errors (diagnosed on stderr), 2 usage errors.
//
//===----------------------------------------------------------------------===//
#include "tools/Commands.h"

#include "rigc/Format.h"

#include <CLI/CLI.hpp>

#include <iostream>

#ifndef RIGC_VERSION
#define RIGC_VERSION "0.0.0"
#endif

/// Help and version text go through std::cout; a full disk or a closed pipe
/// there is an error too (the outputs themselves report their own).
static int checkedExit(int exitCode) {
  if (!std::cout.flush()) {
    std::cerr << "rigc: error: cannot write to standard output\n";
    return 1;
  }
  return exitCode;
}

int main(int argc, char **argv) {
  CLI::App app{"rigc: compiles Maya rig expressions into compact bytecode or C++ for a game "
               "engine's runtime"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("rigc ") + RIGC_VERSION +
                                        "\nwrites .rigb bytecode format version " +
                                        std::to_string(rigc::format::kVersion));
  int exitCode = 0;
  rigc::tools::addCompileCommand(app, exitCode);
  rigc::tools::addOptCommand(app, exitCode);
  rigc::tools::addEvalCommand(app, exitCode);
  rigc::tools::addDisasmCommand(app, exitCode);
  rigc::tools::addPoseCommand(app, exitCode);
  try {
    app.parse(argc, argv);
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
