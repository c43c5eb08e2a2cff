//===- Commands.h - the rigc subcommands ------------------------------------===//
//
// Each subcommand lives in its own file and registers itself on the CLI11 app.
// Its callback stores the process exit code in `exitCode`: 0 success, 1 input
// errors (diagnosed), 2 usage errors.
//
//===----------------------------------------------------------------------===//
#pragma once

namespace CLI {
class App;
}

namespace rigc::tools {

void addCompileCommand(CLI::App &app, int &exitCode); // tools/CompileCommand.cpp
void addOptCommand(CLI::App &app, int &exitCode);     // tools/OptCommand.cpp
void addEvalCommand(CLI::App &app, int &exitCode);    // tools/EvalCommand.cpp
void addDisasmCommand(CLI::App &app, int &exitCode);  // tools/DisasmCommand.cpp
void addPoseCommand(CLI::App &app, int &exitCode);    // tools/PoseCommand.cpp
void addCharacterCommand(CLI::App &app, int &exitCode); // tools/CharacterCommand.cpp
// `rigc inspect` is two halves: rigc lists it and execs rigc-inspect with its
// arguments (tools/InspectLauncher.cpp); rigc-inspect defines its options and
// runs the server (tools/inspect/InspectCommand.cpp, tools/CMakeLists.txt).
void addInspectLauncher(CLI::App &app, int &exitCode); // tools/InspectLauncher.cpp
void addInspectCommand(CLI::App &app, int &exitCode);  // tools/inspect/InspectCommand.cpp

/// The one line `rigc --help` shows for `rigc inspect`, and its own --help.
inline constexpr const char *kInspectSummary =
    "Serve a page on 127.0.0.1 that shows the rig (or character): every pass's IR and tree, the "
    "bytecode, a slider per input and the outputs the runtime computes, recompiled when a file "
    "changes";

} // namespace rigc::tools
