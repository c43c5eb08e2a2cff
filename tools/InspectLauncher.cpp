//===- InspectLauncher.cpp - rigc inspect runs rigc-inspect --------------------===//
//
// `rigc inspect ARGS...` replaces the rigc process with rigc-inspect ARGS...,
// found in the running rigc's own directory (cmake --install puts both in
// bin/). Only rigc-inspect links cpp-httplib and through it OpenSSL, Brotli
// and zlib, whose loading and initialisation cost every other command ~40%
// of a small compile (tools/CMakeLists.txt). exec keeps the process: its
// standard streams, its exit status and the SIGINT / SIGTERM a caller sends.
//
//===----------------------------------------------------------------------===//
#include "tools/Commands.h"
#include "tools/InspectLauncher.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace rigc::tools {

int execInspectServer(const std::vector<std::string> &args) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::cerr << "rigc: error: cannot find rigc-inspect: /proc/self/exe: " << ec.message() << "\n";
    return 1;
  }
  const std::string helper = (self.parent_path() / "rigc-inspect").string();
  // rigc-inspect's argv[0] is rigc's, so its help and errors read as rigc's.
  std::vector<char *> argv{const_cast<char *>(args.empty() ? "rigc" : args[0].c_str())};
  for (size_t i = 2; i < args.size(); ++i)
    argv.push_back(const_cast<char *>(args[i].c_str())); // execv only reads them
  argv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  execv(helper.c_str(), argv.data());
  std::cerr << "rigc: error: cannot run " << helper
            << " (rigc inspect's server, installed next to rigc): " << std::strerror(errno)
            << "\n";
  return 1;
}

void addInspectLauncher(CLI::App &app, int &exitCode) {
  // runCommandLine execs before CLI11 sees `rigc inspect ...` (CLI11 would
  // drop a `--`); this entry lists the command in `rigc --help` and passes on
  // what follows it should CLI11 ever match it elsewhere.
  CLI::App *cmd = app.add_subcommand("inspect", kInspectSummary);
  cmd->prefix_command()->allow_extras()->set_help_flag();
  cmd->callback([cmd, &app, &exitCode] {
    std::vector<std::string> args{app.get_name(), "inspect"};
    for (const std::string &arg : cmd->remaining())
      args.push_back(arg);
    exitCode = execInspectServer(args);
  });
}

} // namespace rigc::tools
