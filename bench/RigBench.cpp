//===- RigBench.cpp - one character's expressions on every engine -----------===//
//
// Workload (2) of docs/performance.md: the synthetic 134-expression character
// (the seed talk's statistics), evaluated by the recursive VM, the iterative
// VM, the reference interpreter and the generated C++ compiled into this
// binary, on the same inputs. Inputs change every iteration (64 precomputed
// poses, cycled) so nothing can be hoisted out of the loop. Before timing,
// every engine is checked against the generated C++ (1e-4 relative).
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "ir/Interpreter.h"
#include "ir/Rig.h"
#include "passes/PassManager.h"
#include "rigc/Program.h"

#include "synthetic134.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <stdexcept>

namespace {

constexpr int kPoses = 64;

struct Workload {
  rigc::Program program;
  std::vector<std::vector<float>> poses; ///< channel arrays, plug order of the .rigb
  std::vector<uint32_t> inputPlugs;      ///< plugs no expression writes
  rigc::ir::Module module;               ///< -O2 IR, for the interpreter
  std::vector<std::vector<uint32_t>> functionInputs, functionOutputs; ///< plug indices
  std::vector<size_t> order;
};

Workload &workload() {
  static Workload w = [] {
    Workload w;
    std::ifstream in(RIGC_SYNTHETIC_RIGB, std::ios::binary);
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
    auto status = rigc::Program::load(bytes, w.program);
    if (!status.ok())
      throw std::runtime_error("cannot load " RIGC_SYNTHETIC_RIGB ": " + status.message);
    if (w.program.plugCount() != static_cast<uint32_t>(rig::kNumPlugs))
      throw std::runtime_error("the .rigb and the generated C++ disagree on the plug table");
    for (uint32_t p = 0; p < w.program.plugCount(); ++p)
      if (!w.program.isOutput(p))
        w.inputPlugs.push_back(p);
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> angle(-90.0f, 90.0f);
    for (int k = 0; k < kPoses; ++k) {
      std::vector<float> channels(w.program.plugCount(), 0.0f);
      w.program.initializeChannels(channels);
      for (uint32_t p : w.inputPlugs)
        channels[p] = angle(rng);
      w.poses.push_back(std::move(channels));
    }
    // The interpreter runs the same -O2 IR through the rig's dependency order.
    rigc::SourceManager sm;
    std::ostringstream errors;
    rigc::DiagnosticEngine diag(sm, errors);
    std::vector<rigc::ast::Expression> exprs;
    if (!rigc::frontend::readFile(RIGC_SYNTHETIC_XML, sm, diag, exprs))
      throw std::runtime_error(errors.str());
    for (const auto &e : exprs) {
      rigc::ir::Function f;
      rigc::frontend::lowerToIR(e, diag, f);
      w.module.functions.push_back(std::move(f));
    }
    rigc::passes::PassManager pm;
    std::string error;
    pm.addPasses(rigc::passes::pipelineForLevel(2, false), error);
    diag.setWarningsEnabled(false);
    pm.run(w.module, diag, errors);
    rigc::ir::orderByDependency(w.module, w.order, diag);
    for (const auto &f : w.module.functions) {
      std::vector<uint32_t> ins, outs;
      for (const auto &i : f.inputs)
        ins.push_back(w.program.findPlug(i.plug));
      for (const auto &o : f.outputs)
        outs.push_back(w.program.findPlug(o.plug));
      w.functionInputs.push_back(ins);
      w.functionOutputs.push_back(outs);
    }
    return w;
  }();
  return w;
}

void interpretRig(const Workload &w, std::vector<float> &channels) {
  std::vector<float> args;
  for (size_t fi : w.order) {
    args.clear();
    for (uint32_t p : w.functionInputs[fi])
      args.push_back(channels[p]);
    auto out = rigc::ir::interpret(w.module.functions[fi], args);
    for (size_t k = 0; k < out.size(); ++k)
      channels[w.functionOutputs[fi][k]] = out[k];
  }
}

/// Every engine must agree with the generated C++ before anything is timed.
bool checkEngines() {
  Workload &w = workload();
  for (const auto &pose : w.poses) {
    std::vector<float> ref = pose, rec = pose, it = pose, interp = pose;
    rig::evaluateRig(ref.data());
    w.program.evaluateRecursive(rec);
    w.program.evaluateIterative(it);
    interpretRig(w, interp);
    for (size_t p = 0; p < ref.size(); ++p) {
      float tol = 1e-4f * std::max(1.0f, std::fabs(ref[p]));
      if (std::fabs(rec[p] - ref[p]) > tol || std::fabs(it[p] - ref[p]) > tol ||
          std::fabs(interp[p] - ref[p]) > tol) {
        std::fprintf(stderr, "engines disagree on plug %s\n",
                     std::string(w.program.plugName(static_cast<uint32_t>(p))).c_str());
        return false;
      }
    }
  }
  return true;
}

template <typename Evaluate> void runCharacter(benchmark::State &state, Evaluate evaluate) {
  if (!checkEngines()) {
    state.SkipWithError("engines disagree");
    return;
  }
  Workload &w = workload();
  std::vector<float> channels(w.program.plugCount());
  size_t k = 0;
  for (auto _ : state) {
    // A fresh pose every iteration: copy its inputs in (the outputs are
    // written by the evaluation itself).
    const std::vector<float> &pose = w.poses[k++ % kPoses];
    for (uint32_t p : w.inputPlugs)
      channels[p] = pose[p];
    evaluate(w, channels);
    benchmark::DoNotOptimize(channels.data());
    benchmark::ClobberMemory();
  }
  state.counters["expressions"] = w.program.expressionCount();
  state.counters["ns/expr"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * w.program.expressionCount(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Character_GeneratedCpp(benchmark::State &state) {
  runCharacter(state, [](Workload &, std::vector<float> &c) { rig::evaluateRig(c.data()); });
}
void BM_Character_VmRecursive(benchmark::State &state) {
  runCharacter(state, [](Workload &w, std::vector<float> &c) { w.program.evaluateRecursive(c); });
}
void BM_Character_VmIterative(benchmark::State &state) {
  runCharacter(state, [](Workload &w, std::vector<float> &c) { w.program.evaluateIterative(c); });
}
void BM_Character_Interpreter(benchmark::State &state) {
  runCharacter(state, [](Workload &w, std::vector<float> &c) { interpretRig(w, c); });
}

BENCHMARK(BM_Character_GeneratedCpp);
BENCHMARK(BM_Character_VmRecursive);
BENCHMARK(BM_Character_VmIterative);
BENCHMARK(BM_Character_Interpreter);

} // namespace

BENCHMARK_MAIN();
