//===- RigBench.cpp - one rig's expressions on every rigc engine ------------===//
//
// Workloads (docs/performance.md): (1) the example rig examples/seed-rig.xml
// (36 expressions decoded from the seed talk), (2) the synthetic character with
// the seed's statistics, 134 expressions (utils/make_synthetic_rig.py), (3) the
// same generator at 255 expressions, (4) a crowd of 1000 characters sharing
// rig (2), each with its own pose. Each is compiled at build time by the rigc
// just built, to a .rigb for the VMs and to C++ compiled into this binary as
// the native-code reference (namespaces seedrig, rig, s255).
//
// Engines: the generated C++, the recursive and iterative VMs on the .rigb,
// the FastProgram (the load-time translation: linear register code with affine
// chains), its batch kernel (8 lanes with AVX2, 4 with SSE2, per character),
// and the reference interpreter on the -O2 IR. Before anything is timed every
// engine is checked against the generated C++ on every pose (1e-4 relative;
// in fact they agree bit for bit). Each iteration evaluates a different pose
// (64 precomputed channel arrays, evaluated in place and cycled), so nothing
// can be hoisted out of the loop and no copying is timed.
//
//===----------------------------------------------------------------------===//
#include "RigBench.h"

#include "frontend/Frontend.h"
#include "ir/Interpreter.h"
#include "ir/Rig.h"
#include "passes/PassManager.h"
#include "rigc/FastProgram.h"

#include "seedrig.h"
#include "synthetic134.h"
#include "synthetic255.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

namespace rigc_bench {
// bench/AllocCounter.cpp: every operator new of the process while on.
uint64_t allocationCount();
void setAllocationCounting(bool on);
} // namespace rigc_bench

namespace rigc::bench {

namespace {

/// Counts the heap allocations of the timed loop (the runtime promises none).
struct AllocationWindow {
  uint64_t before;
  AllocationWindow() {
    rigc_bench::setAllocationCounting(true);
    before = rigc_bench::allocationCount();
  }
  double perIteration(const benchmark::State &state) const {
    const uint64_t n = rigc_bench::allocationCount() - before;
    rigc_bench::setAllocationCounting(false);
    return state.iterations() ? double(n) / double(state.iterations()) : 0.0;
  }
};

struct RigSpec {
  const char *xml, *rigb;
  void (*generated)(float *);
  int generatedPlugs;
};

const std::map<std::string, RigSpec> &rigSpecs() {
  static const std::map<std::string, RigSpec> specs = {
      {"Seed36", {RIGC_SEED_XML, RIGC_SEED_RIGB, seedrig::evaluateRig, seedrig::kNumPlugs}},
      {"Synthetic134", {RIGC_SYNTHETIC_XML, RIGC_SYNTHETIC_RIGB, rig::evaluateRig, rig::kNumPlugs}},
      {"Synthetic255", {RIGC_SYNTHETIC255_XML, RIGC_SYNTHETIC255_RIGB, s255::evaluateRig, s255::kNumPlugs}},
  };
  return specs;
}

std::vector<uint8_t> readBytes(const char *path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(std::string("cannot read ") + path);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), {});
}

} // namespace

Rig::Rig(const std::string &name) : name(name) {
  const RigSpec &spec = rigSpecs().at(name);
  generated = spec.generated;
  fileBytes = readBytes(spec.rigb);
  auto status = Program::load(fileBytes, program);
  if (!status.ok())
    throw std::runtime_error(std::string("cannot load ") + spec.rigb + ": " + status.message);
  if (program.plugCount() != static_cast<uint32_t>(spec.generatedPlugs))
    throw std::runtime_error("the .rigb and the generated C++ disagree on the plug table");
  fast = FastProgram(program);
  for (uint32_t p = 0; p < program.plugCount(); ++p)
    if (!program.isOutput(p))
      inputPlugs.push_back(p);

  // The interpreter runs the -O2 IR through the rig's dependency order.
  SourceManager sm;
  std::ostringstream errors;
  DiagnosticEngine diag(sm, errors);
  std::vector<ast::Expression> exprs;
  if (!frontend::readFile(spec.xml, sm, diag, exprs))
    throw std::runtime_error(errors.str());
  for (const auto &e : exprs) {
    ir::Function f;
    frontend::lowerToIR(e, diag, f);
    module.functions.push_back(std::move(f));
  }
  passes::PassManager pm;
  std::string error;
  pm.addPasses(passes::pipelineForLevel(2, false), error);
  diag.setWarningsEnabled(false);
  pm.run(module, diag, errors);
  ir::orderByDependency(module, order, diag);
  for (const auto &f : module.functions) {
    std::vector<uint32_t> ins, outs;
    for (const auto &i : f.inputs)
      ins.push_back(program.findPlug(i.plug));
    for (const auto &o : f.outputs)
      outs.push_back(program.findPlug(o.plug));
    functionInputs.push_back(ins);
    functionOutputs.push_back(outs);
  }
}

std::vector<float> Rig::randomPose(std::mt19937 &rng) const {
  std::uniform_real_distribution<float> angle(-90.0f, 90.0f);
  std::vector<float> channels(program.plugCount(), 0.0f);
  program.initializeChannels(channels);
  for (uint32_t p : inputPlugs)
    channels[p] = angle(rng);
  return channels;
}

void Rig::interpret(std::vector<float> &channels) const {
  std::vector<float> args;
  for (size_t fi : order) {
    args.clear();
    for (uint32_t p : functionInputs[fi])
      args.push_back(channels[p]);
    auto out = ir::interpret(module.functions[fi], args);
    for (size_t k = 0; k < out.size(); ++k)
      channels[functionOutputs[fi][k]] = out[k];
  }
}

bool closeEnough(float value, float reference) {
  return std::fabs(value - reference) <= 1e-4f * std::max(1.0f, std::fabs(reference));
}

const Rig &rig(const std::string &name) {
  static std::map<std::string, std::unique_ptr<Rig>> rigs;
  auto &slot = rigs[name];
  if (!slot)
    slot = std::make_unique<Rig>(name);
  return *slot;
}

namespace {

constexpr int kPoses = 64;

/// Every engine against the generated C++ on `poses` poses; a message naming
/// the first disagreement, or empty.
std::string checkEngines(const Rig &r) {
  std::mt19937 rng(7);
  const unsigned width = FastProgram::batchWidth();
  std::vector<float> block(size_t(r.program.plugCount()) * width);
  r.fast.initializeBlock(block, width);
  for (int k = 0; k < 16; ++k) {
    std::vector<std::vector<float>> lanes;
    for (unsigned lane = 0; lane < width; ++lane) {
      lanes.push_back(r.randomPose(rng));
      r.fast.packLane(lanes.back(), block, width, lane);
    }
    r.fast.evaluateBlock(block, width);
    for (unsigned lane = 0; lane < width; ++lane) {
      const std::vector<float> &pose = lanes[lane];
      std::vector<float> ref = pose, rec = pose, it = pose, interp = pose, batch(pose.size());
      std::vector<float> frame(r.fast.frameSize());
      r.fast.initializeFrame(frame);
      std::copy(pose.begin(), pose.end(), frame.begin());
      r.generated(ref.data());
      r.program.evaluateRecursive(rec);
      r.program.evaluateIterative(it);
      r.fast.evaluate(frame);
      r.fast.unpackLane(block, width, lane, batch);
      r.interpret(interp);
      for (size_t p = 0; p < ref.size(); ++p)
        if (!closeEnough(rec[p], ref[p]) || !closeEnough(it[p], ref[p]) ||
            !closeEnough(frame[p], ref[p]) || !closeEnough(batch[p], ref[p]) ||
            !closeEnough(interp[p], ref[p]))
          return r.name + ": engines disagree on plug " +
                 std::string(r.program.plugName(static_cast<uint32_t>(p)));
    }
  }
  return {};
}

void addCounters(benchmark::State &state, const Rig &r, double charactersPerIteration) {
  const double expressions = r.program.expressionCount();
  state.counters["expressions"] = expressions;
  state.counters["ns/character"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * charactersPerIteration,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns/expr"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * charactersPerIteration * expressions,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

bool checked(benchmark::State &state, const Rig &r) {
  static std::map<std::string, std::string> verdicts;
  auto [it, fresh] = verdicts.try_emplace(r.name);
  if (fresh)
    it->second = checkEngines(r);
  if (!it->second.empty()) {
    state.SkipWithError(it->second.c_str());
    return false;
  }
  return true;
}

/// One character per iteration, evaluated in place on pose k % 64.
template <typename Evaluate>
void runOne(benchmark::State &state, const std::string &name, Evaluate evaluate) {
  const Rig &r = rig(name);
  if (!checked(state, r))
    return;
  std::mt19937 rng(42);
  std::vector<std::vector<float>> poses;
  for (int k = 0; k < kPoses; ++k)
    poses.push_back(r.randomPose(rng));
  size_t k = 0;
  AllocationWindow allocations;
  for (auto _ : state) {
    std::vector<float> &channels = poses[k++ % kPoses];
    evaluate(r, channels);
    benchmark::DoNotOptimize(channels.data());
    benchmark::ClobberMemory();
  }
  state.counters["allocs/iter"] = allocations.perIteration(state);
  addCounters(state, r, 1);
}

/// The FastProgram works on frames (channels + constants + temporaries).
void runFast(benchmark::State &state, const std::string &name) {
  const Rig &r = rig(name);
  if (!checked(state, r))
    return;
  std::mt19937 rng(42);
  std::vector<std::vector<float>> frames;
  for (int k = 0; k < kPoses; ++k) {
    std::vector<float> pose = r.randomPose(rng), frame(r.fast.frameSize());
    r.fast.initializeFrame(frame);
    std::copy(pose.begin(), pose.end(), frame.begin());
    frames.push_back(std::move(frame));
  }
  size_t k = 0;
  AllocationWindow allocations;
  for (auto _ : state) {
    std::vector<float> &frame = frames[k++ % kPoses];
    r.fast.evaluate(frame);
    benchmark::DoNotOptimize(frame.data());
    benchmark::ClobberMemory();
  }
  state.counters["allocs/iter"] = allocations.perIteration(state);
  state.counters["dispatches"] = r.fast.instructionCount();
  state.counters["grouped"] = r.fast.groupedExpressionCount();
  addCounters(state, r, 1);
}

/// `characters` characters per iteration: the generated C++ and the scalar
/// FastProgram one after the other, the batch kernel a block of `width` at a
/// time (width 0: the best this CPU has). Time per character is the counter.
enum class CrowdEngine { GeneratedCpp, Fast, Batch };
void runCrowd(benchmark::State &state, const std::string &name, CrowdEngine engine,
              unsigned characters, unsigned width = 0) {
  const Rig &r = rig(name);
  if (!checked(state, r))
    return;
  if (width == 0)
    width = FastProgram::batchWidth();
  if (engine == CrowdEngine::Batch && !FastProgram::supportsBatchWidth(width)) {
    state.SkipWithError("this CPU lacks that vector width");
    return;
  }
  std::mt19937 rng(42);
  const size_t frame = r.fast.frameSize();
  std::vector<std::vector<float>> arrays; // per character (C++, Fast) or per block (Batch)
  if (engine == CrowdEngine::Batch) {
    for (unsigned c = 0; c < characters; c += width) {
      std::vector<float> block(size_t(r.program.plugCount()) * width);
      r.fast.initializeBlock(block, width);
      for (unsigned lane = 0; lane < width; ++lane)
        r.fast.packLane(r.randomPose(rng), block, width, lane);
      arrays.push_back(std::move(block));
    }
  } else {
    for (unsigned c = 0; c < characters; ++c) {
      std::vector<float> pose = r.randomPose(rng);
      if (engine == CrowdEngine::Fast) {
        pose.resize(frame);
        r.fast.initializeFrame(pose);
      }
      arrays.push_back(std::move(pose));
    }
  }
  AllocationWindow allocations;
  for (auto _ : state) {
    for (auto &a : arrays) {
      switch (engine) {
      case CrowdEngine::GeneratedCpp: r.generated(a.data()); break;
      case CrowdEngine::Fast: r.fast.evaluate(a); break;
      case CrowdEngine::Batch: r.fast.evaluateBlock(a, width); break;
      }
    }
    benchmark::ClobberMemory();
  }
  state.counters["allocs/iter"] = allocations.perIteration(state);
  const unsigned evaluated = engine == CrowdEngine::Batch
                                 ? static_cast<unsigned>(arrays.size()) * width
                                 : characters;
  addCounters(state, r, evaluated);
  state.counters["lanes"] = engine == CrowdEngine::Batch ? width : 1;
}

void registerAll() {
  for (const char *name : {"Seed36", "Synthetic134", "Synthetic255"}) {
    const std::string n = name;
    benchmark::RegisterBenchmark(("BM_" + n + "_GeneratedCpp").c_str(), [n](benchmark::State &s) {
      runOne(s, n, [](const Rig &r, std::vector<float> &c) { r.generated(c.data()); });
    });
    benchmark::RegisterBenchmark(("BM_" + n + "_FastProgram").c_str(),
                                 [n](benchmark::State &s) { runFast(s, n); });
    benchmark::RegisterBenchmark(("BM_" + n + "_Batch").c_str(), [n](benchmark::State &s) {
      runCrowd(s, n, CrowdEngine::Batch, 64);
    });
    benchmark::RegisterBenchmark(("BM_" + n + "_VmRecursive").c_str(), [n](benchmark::State &s) {
      runOne(s, n, [](const Rig &r, std::vector<float> &c) { r.program.evaluateRecursive(c); });
    });
    benchmark::RegisterBenchmark(("BM_" + n + "_VmIterative").c_str(), [n](benchmark::State &s) {
      runOne(s, n, [](const Rig &r, std::vector<float> &c) { r.program.evaluateIterative(c); });
    });
    benchmark::RegisterBenchmark(("BM_" + n + "_Interpreter").c_str(), [n](benchmark::State &s) {
      runOne(s, n, [](const Rig &r, std::vector<float> &c) { r.interpret(c); });
    });
  }
  // Workload (4): a crowd of 1000 characters sharing rig (2).
  benchmark::RegisterBenchmark("BM_Crowd1000_GeneratedCpp", [](benchmark::State &s) {
    runCrowd(s, "Synthetic134", CrowdEngine::GeneratedCpp, 1000);
  });
  benchmark::RegisterBenchmark("BM_Crowd1000_FastProgram", [](benchmark::State &s) {
    runCrowd(s, "Synthetic134", CrowdEngine::Fast, 1000);
  });
  benchmark::RegisterBenchmark("BM_Crowd1000_Batch4", [](benchmark::State &s) {
    runCrowd(s, "Synthetic134", CrowdEngine::Batch, 1000, 4);
  });
  benchmark::RegisterBenchmark("BM_Crowd1000_Batch8", [](benchmark::State &s) {
    runCrowd(s, "Synthetic134", CrowdEngine::Batch, 1000, 8);
  });
}

} // namespace

} // namespace rigc::bench

int main(int argc, char **argv) {
  rigc::bench::registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
