//===- rigc.cpp - the rigc command ------------------------------------------===//
//
//   rigc compile FILE...     expressions -> bytecode, C++, IR, JSON, Graphviz
//   rigc opt FILE.rir        run passes over textual IR, like LLVM's opt
//   rigc eval FILE...        evaluate a rig on plug values
//   rigc disasm FILE.rigb    compiled rig as readable text
//   rigc pose RIG.json       pose a character: animation matrices in, render pose out
//   rigc character SCENE.ma  a character (.rigc) from a Maya scene: skeleton and rig
//   rigc inspect FILE...     a local web page: sliders, outputs, passes, hot reload
//                            (execs rigc-inspect, tools/rigc-inspect.cpp)
//
// Exit codes: 0 success, 1 input errors (diagnosed on stderr), 2 usage errors.
// Everything is in tools/Driver.cpp, so tests can run command lines in process.
//
//===----------------------------------------------------------------------===//
#include "tools/Driver.h"

int main(int argc, char **argv) {
  return rigc::tools::runCommandLine(std::vector<std::string>(argv, argv + argc));
}
