//===- GrowthBench.cpp - time against input size for issue 14's shapes -----===//
//
// Each shape that once took quadratic time, at 1x, 10x and 100x its size, so
// that time ~ n^k can be read off (docs/reliability.md, "Linear time": k
// from 1x to 100x, the target k <= 1.2). The inputs are built here, in
// memory (the pose shape in a temporary directory, as the readers take
// paths), and run through the library calls the rigc command makes:
//
//   BM_Growth_PoseJoints/<n>    a chain of n joints, one expression, a pose of
//                               every joint: readRigDescription, the .rigc,
//                               Character::load, readPoseFile, findJoint of
//                               every pose key (rigc pose). n = 640 .. 64000.
//   BM_Growth_Locals/<n>        n locals, `float $aK = $aJ + $aK-1;` (J = K/2),
//                               read, lowered and verified: lowering's lookup
//                               of locals. (Its DAG unfolds past the VM's code
//                               limit, so it is not compiled further.)
//                               n = 640 .. 64000.
//   BM_Growth_RandomBytes/<n>   n bytes of random text read as an .expr (the
//                               errors go to a string). n = 10 KB .. 1 MB.
//   BM_Growth_DotIfs/<n>        n sequential ifs on one local, --emit=dot.
//                               n = 16 .. 1600.
//
//===----------------------------------------------------------------------===//
#include "backend/CharacterFile.h"
#include "backend/DotEmitter.h"
#include "backend/RigFile.h"
#include "frontend/Frontend.h"
#include "frontend/RigDescription.h"
#include "ir/Verifier.h"
#include "passes/PassManager.h"
#include "rigc/Character.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

/// .expr text -> IR at -O2, as `rigc compile` does it. False on any error.
bool compileExpr(const std::string &text, rigc::SourceManager &sm, rigc::DiagnosticEngine &diag,
                 std::ostream &log, rigc::ir::Module &module) {
  std::vector<rigc::ast::Expression> expressions;
  const uint32_t id = sm.addBuffer("growth.expr", text);
  if (!rigc::frontend::readExprBuffer(id, "growth", sm, diag, expressions))
    return false;
  for (rigc::ast::Expression &e : expressions) {
    rigc::ir::Function f;
    if (!rigc::frontend::lowerToIR(std::move(e), diag, f))
      return false;
    module.functions.push_back(std::move(f));
  }
  rigc::passes::PassManager pm;
  std::string error;
  return rigc::ir::verify(module, diag) &&
         pm.addPasses(rigc::passes::pipelineForLevel(2, false), error) && pm.run(module, diag, log);
}

/// .expr text -> verified IR, as the frontend of `rigc compile`.
bool lowerExpr(const std::string &text, rigc::SourceManager &sm, rigc::DiagnosticEngine &diag) {
  std::vector<rigc::ast::Expression> expressions;
  rigc::ir::Module module;
  const uint32_t id = sm.addBuffer("growth.expr", text);
  if (!rigc::frontend::readExprBuffer(id, "growth", sm, diag, expressions))
    return false;
  for (rigc::ast::Expression &e : expressions) {
    rigc::ir::Function f;
    if (!rigc::frontend::lowerToIR(std::move(e), diag, f))
      return false;
    module.functions.push_back(std::move(f));
  }
  return rigc::ir::verify(module, diag);
}

std::string localsText(int n) {
  std::string text = "float $a0 = B.rotateX;\n";
  for (int k = 1; k < n; ++k)
    text += "float $a" + std::to_string(k) + " = $a" + std::to_string(k / 2) + " + $a" +
            std::to_string(k - 1) + ";\n";
  return text + "A.translateX = $a" + std::to_string(n - 1) + ";\n";
}

std::string ifsText(int n) {
  std::string text = "float $x = B.rotateX;\n";
  for (int k = 0; k < n; ++k)
    text += "if ($x > " + std::to_string(k) + ") $x = $x * 0.5 + " + std::to_string(k) + ";\n";
  return text + "A.translateX = $x;\n";
}

void BM_Growth_Locals(benchmark::State &state) {
  const std::string text = localsText(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    rigc::SourceManager sm;
    std::ostringstream log;
    rigc::DiagnosticEngine diag(sm, log);
    if (!lowerExpr(text, sm, diag)) {
      state.SkipWithError(log.str().c_str());
      break;
    }
  }
  state.counters["input_bytes"] = static_cast<double>(text.size());
}
BENCHMARK(BM_Growth_Locals)->Arg(640)->Arg(6400)->Arg(64000)->Unit(benchmark::kMillisecond);

void BM_Growth_DotIfs(benchmark::State &state) {
  const std::string text = ifsText(static_cast<int>(state.range(0)));
  size_t dotBytes = 0;
  for (auto _ : state) {
    rigc::SourceManager sm;
    std::ostringstream log, dot;
    rigc::DiagnosticEngine diag(sm, log);
    rigc::ir::Module module;
    if (!compileExpr(text, sm, diag, log, module) || !rigc::backend::emitDot(module, dot, diag)) {
      state.SkipWithError(log.str().c_str());
      break;
    }
    dotBytes = dot.str().size();
  }
  state.counters["dot_bytes"] = static_cast<double>(dotBytes);
}
BENCHMARK(BM_Growth_DotIfs)->Arg(16)->Arg(160)->Arg(1600)->Unit(benchmark::kMillisecond);

void BM_Growth_RandomBytes(benchmark::State &state) {
  std::mt19937 random(1);
  std::string text(static_cast<size_t>(state.range(0)), '\0');
  for (char &c : text)
    c = static_cast<char>(random());
  size_t errorBytes = 0;
  for (auto _ : state) {
    rigc::SourceManager sm;
    std::ostringstream log;
    rigc::DiagnosticEngine diag(sm, log);
    std::vector<rigc::ast::Expression> expressions;
    const uint32_t id = sm.addBuffer("random.expr", text);
    if (rigc::frontend::readExprBuffer(id, "random", sm, diag, expressions)) {
      state.SkipWithError("random bytes read as a valid expression");
      break;
    }
    errorBytes = log.str().size();
  }
  state.counters["error_bytes"] = static_cast<double>(errorBytes);
}
BENCHMARK(BM_Growth_RandomBytes)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

/// A rig description of a chain of n joints, its expression and a pose of
/// every joint, written once into a temporary directory.
struct PoseFiles {
  std::filesystem::path dir, rig, pose;
  explicit PoseFiles(int n) {
    dir = std::filesystem::temp_directory_path() /
          ("rigc-growth-" + std::to_string(getpid()) + "-" + std::to_string(n));
    std::filesystem::create_directories(dir);
    rig = dir / "rig.json";
    pose = dir / "pose.json";
    std::ofstream(dir / "rig.expr") << "J1.translateY = J0.rotateX * 0.5;\n";
    std::ofstream r(rig), p(pose);
    r << "{\"joints\": [\n{\"name\": \"J0\", \"parent\": null}";
    p << "{\n";
    for (int k = 0; k < n; ++k) {
      if (k)
        r << ",\n{\"name\": \"J" << k << "\", \"parent\": \"J" << k - 1
          << "\", \"translate\": [1, 0, 0]}";
      p << (k ? ",\n" : "") << "\"J" << k << "\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]";
    }
    r << "],\n\"animated\": [";
    for (int k = 0; k < n; ++k)
      r << (k ? ", " : "") << "\"J" << k << "\"";
    r << "], \"expressions\": \"rig.expr\"}\n";
    p << "\n}\n";
  }
  ~PoseFiles() { std::filesystem::remove_all(dir); }
};

void BM_Growth_PoseJoints(benchmark::State &state) {
  PoseFiles files(static_cast<int>(state.range(0)));
  // The one expression's bytecode, compiled once: the joints are what grows.
  std::vector<uint8_t> rigb;
  {
    rigc::SourceManager sm;
    std::ostringstream log;
    rigc::DiagnosticEngine diag(sm, log);
    rigc::ir::Module module;
    if (!compileExpr("J1.translateY = J0.rotateX * 0.5;\n", sm, diag, log, module) ||
        !rigc::backend::writeRigFile(module, rigb, diag)) {
      state.SkipWithError(log.str().c_str());
      return;
    }
  }
  for (auto _ : state) {
    rigc::SourceManager sm;
    std::ostringstream log;
    rigc::DiagnosticEngine diag(sm, log);
    rigc::frontend::RigDescription rig;
    std::vector<uint8_t> bytes;
    rigc::Character character;
    std::map<std::string, rigc::Mat4> pose;
    std::map<std::string, rigc::SourceLoc> locs;
    if (!rigc::frontend::readRigDescription(files.rig.string(), sm, diag, rig) ||
        !rigc::backend::writeCharacterFile(rig, rigb, bytes, diag) ||
        !rigc::Character::load(bytes, character).ok ||
        !rigc::frontend::readPoseFile(files.pose.string(), sm, diag, pose, locs)) {
      state.SkipWithError(("the pose shape does not load: " + log.str()).c_str());
      break;
    }
    uint32_t found = 0;
    for (const auto &[name, m] : pose)
      found += character.findJoint(name) < character.jointCount();
    benchmark::DoNotOptimize(found);
  }
}
BENCHMARK(BM_Growth_PoseJoints)->Arg(640)->Arg(6400)->Arg(64000)->Unit(benchmark::kMillisecond);

} // namespace
