//===- InspectCommand.cpp - rigc inspect ---------------------------------------===//
//
//   rigc inspect FILE... [--port N] [--listen ADDR] [--page-dir DIR]
//                [--animated GLOB,...] [--driven GLOB,...] [--engine-* ...]
//                [reader, pass and diagnostic flags as compile]
//
// A local web server for one technical animator: the page (docs/inspector.md)
// shows the rig's expressions, what each pass made of them, their bytecode,
// a slider per input plug and the outputs (and a character's skeleton) the
// runtime computes, recompiled when a file changes (tools/inspect/). Prints
// `rigc inspect: serving http://127.0.0.1:PORT/` once listening, and serves
// until SIGINT or SIGTERM, then exits 0. Linked into rigc-inspect alone
// (tools/rigc-inspect.cpp), which `rigc inspect` execs.
//
// Signals: SIGINT and SIGTERM are blocked in every thread (before any is
// started) and this thread takes them with sigtimedwait, so no code runs in
// a signal handler; the server then stops accepting, finishes the requests
// it has, and the watcher stops.
//
//===----------------------------------------------------------------------===//
#include "tools/Commands.h"

#include "tools/DiagnosticFlags.h"
#include "tools/EngineFlags.h"
#include "tools/PassOptions.h"
#include "tools/ReaderOptions.h"
#include "tools/inspect/FileWatcher.h"
#include "tools/inspect/InspectServer.h"

#include <CLI/CLI.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>

#include <csignal>
#include <ctime>
#include <iostream>
#include <memory>
#include <thread>

namespace rigc::tools {

namespace {

struct InspectOptions {
  inspect::InspectConfig config;
  ReaderFlags reader;
  int port = 0;
  std::string listen = "127.0.0.1";
  std::string pageDir;
};

const char *const kCommand = "rigc inspect";

/// SIGINT and SIGTERM, blocked in this thread and every thread it starts.
sigset_t blockStopSignals() {
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  return stop;
}

void waitForStopSignal(const sigset_t &stop) {
  const timespec tick{0, 200 * 1000 * 1000};
  while (sigtimedwait(&stop, nullptr, &tick) < 0) {
  }
}

/// 127.0.0.0/8, ::1 or localhost: only this machine can connect.
bool isLoopback(const std::string &address) {
  in_addr v4;
  in6_addr v6;
  if (inet_pton(AF_INET, address.c_str(), &v4) == 1)
    return (ntohl(v4.s_addr) >> 24) == 127;
  if (inet_pton(AF_INET6, address.c_str(), &v6) == 1)
    return IN6_IS_ADDR_LOOPBACK(&v6);
  return address == "localhost";
}

/// Serves `session` until a stop signal; 1 when the address cannot be bound.
int serveUntilStopped(inspect::InspectSession &session, const InspectOptions &o,
                      DiagnosticEngine &diag) {
  if (!isLoopback(o.listen))
    std::cerr << kCommand << ": note: listening on " << o.listen
              << ", not the loopback address: anyone who can reach it can use the inspector\n";
  const sigset_t stop = blockStopSignals(); // before the line that tells a test to signal
  inspect::InspectServer server(session, o.listen, inspect::findPageDir(o.pageDir));
  const int port = server.bind(o.port);
  if (port < 0) {
    pthread_sigmask(SIG_UNBLOCK, &stop, nullptr);
    diag.errorInFile(o.listen + ":" + std::to_string(o.port), "cannot listen on this address");
    return 1;
  }
  inspect::FileWatcher watcher(session, std::chrono::milliseconds(200));
  watcher.start(); // before the serving line: an edit made after it is always seen
  std::cout << kCommand << ": serving http://127.0.0.1:" << port << "/" << std::endl;
  std::thread serving([&server] { server.serve(); });
  waitForStopSignal(stop);
  server.stop();
  serving.join();
  watcher.stop();
  pthread_sigmask(SIG_UNBLOCK, &stop, nullptr);
  return 0;
}

int runInspect(InspectOptions &o) {
  if (int usage = resolveReaderFlags("inspect", o.config.files, o.reader))
    return usage;
  SourceManager sm;
  DiagnosticEngine diag(sm, std::cerr);
  if (!applyDiagnosticFlags(o.config.diagnostics, diag, kCommand))
    return 2;
  if (std::string problem = checkPassFlags(o.config.passes); !problem.empty())
    return usageError(diag, kCommand, problem);
  o.config.reader = o.reader.options;
  inspect::InspectSession session(o.config);
  session.recompile(); // a file that does not compile yet is shown, and picked up when fixed
  return serveUntilStopped(session, o, diag);
}

} // namespace

void addInspectCommand(CLI::App &app, int &exitCode) {
  auto opts = std::make_shared<InspectOptions>();
  CLI::App *cmd = app.add_subcommand("inspect", kInspectSummary);
  cmd->add_option("files", opts->config.files,
                  "Expression files (.expr, .xml, .ma), a rig description (RIG.json), or a "
                  "scene with joints (.ma) and more expression files")
      ->required()
      ->check(CLI::ExistingFile); // not standard input: the files are watched
  cmd->add_option("--port", opts->port, "Port to listen on (default: a free one)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--listen", opts->listen,
                  "Address to listen on (default: 127.0.0.1, the loopback)");
  cmd->add_option("--page-dir", opts->pageDir,
                  "The page's files (default: $RIGC_PAGE_DIR, the source tree's, the installed)");
  cmd->add_option("--animated", opts->config.scene.animated,
                  "A scene's joints the animation drives besides those the rig reads (as "
                  "rigc character)")
      ->delimiter(',');
  cmd->add_option("--driven", opts->config.scene.driven,
                  "A scene's joints the rig drives that the animation must not (as rigc character)")
      ->delimiter(',');
  addEngineFlags(*cmd, opts->config.scene.engine);
  addReaderFlags(*cmd, opts->reader);
  addPassFlags(*cmd, opts->config.passes, /*withOptLevels=*/true);
  addDiagnosticFlags(*cmd, opts->config.diagnostics);
  cmd->callback([opts, &exitCode] { exitCode = runInspect(*opts); });
}

} // namespace rigc::tools
