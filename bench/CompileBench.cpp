//===- CompileBench.cpp - what compiling rigs costs, in process and as a tool ===//
//
// The compiler runs in an artist's tools and a game's build, so its time
// matters too:
//
//   BM_Compile/<level>        the 147-joint character's 134 expressions
//                             (bench/jobs.cmake) from XML text in memory to
//                             .rigb bytes at -O0, -O1, -O2: read the XML,
//                             lower, verify, the level's pass pipeline,
//                             dependency order, bytecode. The library calls
//                             `rigc compile` makes (tools/CompileCommand.cpp),
//                             without the file I/O.
//   BM_CompileGrowth/<n>      the same at -O2 for the synthetic rig at 134,
//                             1340 and 13400 expressions, so growth that is
//                             worse than linear shows (per_expression).
//   BM_CompileGame_Process    the rigc executable run once on a 45-character
//                             game (45 seeds, 6030 expressions, one joint-name
//                             prefix per character so the plugs are distinct),
//                             all compiled into one .rigb: process start,
//                             reading 45 files, compiling, writing.
//   BM_CompileGame_ProcessPerCharacter
//                             the same 45 files, one rigc process each, as a
//                             build system with one rule per character runs it.
//
// Before timing each output is checked: the bytes must load with
// rigc::Program::load and hold the expected number of expressions, and
// BM_Compile's must equal what `rigc compile -O<level>` wrote at build time.
//
//===----------------------------------------------------------------------===//
#include "backend/RigFile.h"
#include "frontend/Frontend.h"
#include "ir/Rig.h"
#include "ir/Verifier.h"
#include "passes/PassManager.h"
#include "rigc/Program.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <iterator>
#include <set>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

extern char **environ;

namespace {

std::string readText(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// XML text -> .rigb bytes at one optimization level, as `rigc compile` does
/// it. Returns false with the diagnostics in `errors`.
bool compileXml(const std::string &name, const std::string &text, int level,
                std::vector<uint8_t> &bytes, std::string &errors) {
  rigc::SourceManager sm;
  std::ostringstream diagnostics;
  rigc::DiagnosticEngine diag(sm, diagnostics);
  std::vector<rigc::ast::Expression> expressions;
  const uint32_t id = sm.addBuffer(name, text);
  bool ok = rigc::frontend::readXmlBuffer(id, sm, diag, expressions);
  rigc::ir::Module module;
  rigc::ir::UniqueNames used;
  for (const rigc::ast::Expression &e : expressions) {
    rigc::ir::Function f;
    if (!ok || !rigc::frontend::lowerToIR(e, diag, f)) {
      ok = false;
      continue;
    }
    // Unique function names, as the tool makes them (the emitters key on them).
    f.name = used.make(f.name.empty() ? std::string("expr") : f.name);
    module.functions.push_back(std::move(f));
  }
  ok = ok && diag.errorCount() == 0 && rigc::ir::verify(module, diag);
  if (ok) {
    rigc::passes::PassManager pm;
    std::string error;
    ok = pm.addPasses(rigc::passes::pipelineForLevel(level, false), error) &&
         pm.run(module, diag, diagnostics);
    errors += error;
  }
  std::vector<size_t> order;
  ok = ok && rigc::ir::orderByDependency(module, order, diag) && diag.errorCount() == 0 &&
       rigc::backend::writeRigFile(module, bytes, diag);
  errors += diagnostics.str();
  return ok;
}

bool loadsWith(const std::vector<uint8_t> &bytes, uint32_t expressions, std::string &why) {
  rigc::Program p;
  rigc::LoadStatus s = rigc::Program::load(bytes, p);
  if (!s.ok()) {
    why = "the output does not load: " + s.message;
    return false;
  }
  if (p.expressionCount() != expressions) {
    why = "the output has " + std::to_string(p.expressionCount()) + " expressions, not " +
          std::to_string(expressions);
    return false;
  }
  return true;
}

void compileBenchmark(benchmark::State &state, const std::string &path, int level,
                      uint32_t expressions) {
  const std::string text = readText(path);
  std::vector<uint8_t> bytes;
  std::string errors, why;
  if (text.empty() || !compileXml(path, text, level, bytes, errors) ||
      !loadsWith(bytes, expressions, why)) {
    state.SkipWithError(("cannot compile " + path + ": " + errors + why).c_str());
    return;
  }
  for (auto _ : state) {
    bytes.clear();
    errors.clear();
    if (!compileXml(path, text, level, bytes, errors)) {
      state.SkipWithError(errors.c_str());
      break;
    }
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["expressions"] = expressions;
  state.counters["rigb_bytes"] = static_cast<double>(bytes.size());
  state.counters["per_expression"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * expressions,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Compile(benchmark::State &state) {
  const int level = static_cast<int>(state.range(0));
  // The same bytes as the rigc executable writes at this level, or this is
  // not measuring what `rigc compile` does.
  const std::string path = RIGC_JOB_CHARACTER_XML, text = readText(path),
                    expected = readText(RIGC_JOB_CHARACTER_RIGB_PREFIX + std::to_string(level) + ".rigb");
  std::vector<uint8_t> bytes;
  std::string errors;
  if (!compileXml(path, text, level, bytes, errors) || expected.empty() ||
      std::string(bytes.begin(), bytes.end()) != expected) {
    state.SkipWithError("the in-process compile differs from `rigc compile`'s output");
    return;
  }
  compileBenchmark(state, path, level, 134);
}
BENCHMARK(BM_Compile)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_CompileGrowth(benchmark::State &state) {
  const auto n = static_cast<uint32_t>(state.range(0));
  compileBenchmark(state, std::string(RIGC_JOB_GROWTH_DIR) + "/growth" + std::to_string(n) + ".xml",
                   2, n);
}
BENCHMARK(BM_CompileGrowth)->Arg(134)->Arg(1340)->Arg(13400)->Unit(benchmark::kMillisecond);

/// Runs `argv` (argv[0] a path) and returns its exit status, -1 if it could not run.
int runProcess(const std::vector<std::string> &args) {
  std::vector<char *> argv;
  for (const std::string &a : args)
    argv.push_back(const_cast<char *>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status))
    return -1;
  return WEXITSTATUS(status);
}

std::vector<std::string> gameFiles() {
  std::vector<std::string> files;
  std::ifstream list(RIGC_JOB_GAME_LIST);
  for (std::string line; std::getline(list, line);)
    if (!line.empty())
      files.push_back(line);
  return files;
}

void BM_CompileGame_Process(benchmark::State &state) {
  const std::vector<std::string> files = gameFiles();
  std::vector<std::string> args = {RIGC_EXECUTABLE, "compile"};
  args.insert(args.end(), files.begin(), files.end());
  args.insert(args.end(), {"-o", RIGC_JOB_GAME_OUTPUT});
  std::string why;
  if (files.size() != 45 || runProcess(args) != 0) {
    state.SkipWithError("rigc compile of the 45-character game failed");
    return;
  }
  const std::string out = readText(RIGC_JOB_GAME_OUTPUT);
  if (!loadsWith(std::vector<uint8_t>(out.begin(), out.end()), 45 * 134, why)) {
    state.SkipWithError(why.c_str());
    return;
  }
  for (auto _ : state)
    if (runProcess(args) != 0) {
      state.SkipWithError("rigc compile failed");
      break;
    }
  state.counters["characters"] = 45;
  state.counters["expressions"] = 45 * 134;
}
BENCHMARK(BM_CompileGame_Process)->Iterations(10)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_CompileGame_ProcessPerCharacter(benchmark::State &state) {
  const std::vector<std::string> files = gameFiles();
  if (files.size() != 45) {
    state.SkipWithError("the game's file list is not 45 characters");
    return;
  }
  std::vector<std::vector<std::string>> commands;
  for (const std::string &f : files)
    commands.push_back({RIGC_EXECUTABLE, "compile", f, "-o", f + ".rigb"});
  std::string why;
  for (const auto &c : commands) {
    if (runProcess(c) != 0) {
      state.SkipWithError(("rigc compile " + c[2] + " failed").c_str());
      return;
    }
    const std::string out = readText(c[4]);
    if (!loadsWith(std::vector<uint8_t>(out.begin(), out.end()), 134, why)) {
      state.SkipWithError(why.c_str());
      return;
    }
  }
  for (auto _ : state)
    for (const auto &c : commands)
      if (runProcess(c) != 0) {
        state.SkipWithError("rigc compile failed");
        return;
      }
  state.counters["characters"] = 45;
}
BENCHMARK(BM_CompileGame_ProcessPerCharacter)
    ->Iterations(5)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

} // namespace
