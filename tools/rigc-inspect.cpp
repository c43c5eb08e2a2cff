//===- rigc-inspect.cpp - the server behind `rigc inspect` -------------------===//
//
//   rigc-inspect FILE... [inspect's options]     as rigc inspect FILE... [...]
//
// `rigc inspect ARGS...` execs this program with ARGS (tools/InspectLauncher.cpp),
// so only it loads cpp-httplib and OpenSSL (tools/CMakeLists.txt). It runs
// `rigc inspect ARGS...` through the same driver with the inspect command
// alone: the same options, help, errors and exit codes.
//
//===----------------------------------------------------------------------===//
#include "tools/Commands.h"
#include "tools/Driver.h"

int main(int argc, char **argv) {
  std::vector<std::string> args{argc > 0 ? argv[0] : "rigc", "inspect"};
  for (int i = 1; i < argc; ++i)
    args.emplace_back(argv[i]);
  const rigc::tools::Command inspect[] = {{"inspect", rigc::tools::addInspectCommand}};
  return rigc::tools::runCommandLine(args, inspect);
}
