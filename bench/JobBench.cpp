//===- JobBench.cpp - the whole pose job of one character, and of a crowd ---===//
//
// What an engine pays per character per frame, not just the expressions: the
// synthetic 147-joint character (utils/make_synthetic_character.py: 68
// animated joints, 79 helpers, the seed's 134 expressions writing the
// helpers' channels; built to a .rigc by `rigc pose --write-character`)
// through rigc::Character::evaluate: engine model matrices -> Maya channels
// (decomposition of what the rig reads), the 134 expressions, channels ->
// render-pose model matrices for all 147 joints.
//
//   BM_Job_SingleThread       one job per iteration on the calling thread
//   BM_Job_SingleThreadSkin   the same, also writing the skinning matrices
//   BM_Job_SingleThreadZUpColumn  the same character declared for a Z-up,
//                             column-vector engine and the same poses in that
//                             convention: what the conversion at the job's
//                             boundary costs (rigc/EngineConvention.h); its
//                             results are checked first to be the Maya
//                             convention's, converted, bit for bit
//   BM_Job_World              the same on examples/world/world.ma's character
//                             (the arm's 4 joints animated; every other joint
//                             a helper driven by a constraint or the matrix
//                             and utility nodes, which the rig computes from
//                             world matrices it composes from the arm's
//                             channels; the joints and animated counters say
//                             how many)
//   BM_Job_WorldJointsOnly    the same scene's skeleton without any of those
//                             nodes (bench/joints_only_scene.py): the same 4
//                             animated joints, no rig, the helpers at bind.
//                             BM_Job_World minus this is what the world-space
//                             nodes cost per character
//   BM_Job_Expressions        the job's rig program alone on the channel
//                             arrays the job produced (what the VM benchmarks
//                             of RigBench.cpp measure, on this rig)
//   BM_Job_ExpressionsFast    the same on the rig's FastProgram translation,
//                             which is what the job runs
//   BM_Job_Batch/<w>          the batch job (Character::evaluateMany, float,
//                             structure-of-arrays) on the 64-character crowd,
//                             w = 4 or 8 characters per step, one call per
//                             iteration on the calling thread; `per_character`
//                             is the call's time / 64, the figure to set
//                             beside BM_Job_SingleThread (a width the CPU
//                             lacks is skipped). Its results are checked
//                             first against the scalar job's, within the
//                             accuracy docs/rig-format.md states
//   BM_Job_BatchSkin/<w>      the same, also writing the skinning matrices
//   BM_Job_WorldBatch/<w>, BM_Job_WorldJointsOnlyBatch/<w>  the batch job on
//                             the world character and its skeleton alone
//   BM_Job_ThreadPool/<t>     a batch of 64 characters through
//                             rigc::evaluateBatch with t threads running jobs
//                             (the caller plus a ThreadPool of t-1 workers,
//                             which is how ThreadPool counts), timed in wall
//                             clock; `per_character` is the batch time / 64,
//                             so t=1 over t=2 is the scaling on two cores;
//                             `parallelism` (process CPU / wall time) says
//                             whether the threads actually ran at once.
//   BM_Job_Crowd1000/<t>      the same with a crowd of 1000 characters per
//                             batch (the 2-thread target is on this crowd)
//
// Each iteration takes a fresh animation pose from 64 precomputed ones (the
// bind pose with every animated joint rotated by up to +-35 degrees per axis,
// the hips moved and the bones stretched by up to 1 cm), so nothing is hoisted out of the loop. Before timing,
// every pose is run once and checked: the job must accept its buffers, the
// helpers the rig drives must move with the pose, and the batch must give
// each job's single-threaded result bit for bit. `allocs/iter` counts every
// operator new of any thread during the timed calls (bench/AllocCounter.cpp);
// the runtime promises zero.
//
//===----------------------------------------------------------------------===//
#include "rigc/Character.h"
#include "rigc/EngineConvention.h"
#include "rigc/FastProgram.h"
#include "rigc/ThreadPool.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <time.h>

namespace rigc_bench { // bench/AllocCounter.cpp
uint64_t allocationCount();
void setAllocationCounting(bool on);
} // namespace rigc_bench

namespace {

using rigc::Mat4;
using rigc::character_format::kNoIndex;

constexpr int kPoses = 64;
constexpr int kBatch = 64;

/// Allocation counting on for a timed loop's lifetime.
struct CountAllocations {
  CountAllocations() { rigc_bench::setAllocationCounting(true); }
  ~CountAllocations() { rigc_bench::setAllocationCounting(false); }
};

struct JobWorkload {
  rigc::Character character;
  std::vector<std::vector<Mat4>> poses;       ///< animatedCount() model matrices each
  std::vector<std::vector<float>> channels;   ///< the job's channel array for each pose
  std::string error;                          ///< why the workload is unusable, if it is
};

/// An animation pose: every animated joint's bind channels plus a random
/// rotation (and the root a random offset), composed parent-first the way
/// the engine's animation system produces model matrices.
std::vector<Mat4> makePose(const rigc::Character &c, std::mt19937 &rng) {
  std::uniform_real_distribution<float> angle(-35.0f, 35.0f), shift(-20.0f, 20.0f);
  const float units = c.mayaUnitsPerEngineUnit();
  std::vector<Mat4> animModel(c.jointCount()), pose(c.animatedCount());
  for (uint32_t j = 0; j < c.jointCount(); ++j) {
    const rigc::CharacterJoint &joint = c.joint(j);
    rigc::JointChannels ch = joint.bind;
    if (joint.animatedIndex != kNoIndex) {
      for (int k = 0; k < 3; ++k)
        ch.rotate[k] += angle(rng);
      // The root moves; other bones stretch a little (squash and stretch),
      // so the expressions reading translations see them change too.
      for (int k = 0; k < 3; ++k)
        ch.translate[k] += joint.parent == kNoIndex ? shift(rng) : shift(rng) / 20;
    }
    Mat4 local = rigc::composeLocal(ch, joint.jointOrient, joint.rotateOrder);
    for (int k = 12; k < 15; ++k)
      local[k] /= units;
    animModel[j] = joint.parent == kNoIndex ? local : rigc::multiply(local, animModel[joint.parent]);
    if (joint.animatedIndex != kNoIndex)
      pose[joint.animatedIndex] = animModel[j];
  }
  return pose;
}

std::vector<uint8_t> fileBytes(const char *path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), {});
}
std::vector<uint8_t> characterBytes() { return fileBytes(RIGC_JOB_CHARACTER_RIGC); }

/// The character of the .rigc at `path` and its 64 poses, each run once and
/// checked before timing: every job runs and gives finite matrices.
JobWorkload loadWorkload(const char *path) {
  JobWorkload w;
  {
    // allocs/iter = 0 means something only if the counter counts.
    CountAllocations counting;
    const uint64_t before = rigc_bench::allocationCount();
    auto probe = std::make_unique<int>(1);
    benchmark::DoNotOptimize(probe.get());
    if (rigc_bench::allocationCount() != before + 1) {
      w.error = "the allocation counter (bench/AllocCounter.cpp) does not count";
      return w;
    }
  }
  rigc::CharacterLoadStatus s = rigc::Character::load(fileBytes(path), w.character);
  if (!s.ok) {
    w.error = std::string("cannot load ") + path + ": " + s.message;
    return w;
  }
  const rigc::Character &c = w.character;
  std::mt19937 rng(7);
  for (int k = 0; k < kPoses; ++k)
    w.poses.push_back(makePose(c, rng));
  std::vector<Mat4> model(c.jointCount());
  std::vector<float> scratch(c.scratchFloats());
  for (int k = 0; k < kPoses; ++k) {
    if (!c.evaluate(w.poses[k], model, {}, scratch)) {
      w.error = "the job refused its buffers";
      return w;
    }
    for (const Mat4 &m : model)
      for (float v : m)
        if (!std::isfinite(v)) {
          w.error = "the job produced a non-finite matrix";
          return w;
        }
    w.channels.emplace_back(scratch.begin(), scratch.begin() + c.program().plugCount());
  }
  return w;
}

/// How many of the rig's outputs differ between the workload's first two poses.
uint32_t outputsMoved(const JobWorkload &w, uint32_t &outputs) {
  const rigc::Program &p = w.character.program();
  uint32_t moved = 0;
  outputs = 0;
  for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
    if (p.isOutput(plug)) {
      ++outputs;
      moved += w.channels[0][plug] != w.channels[1][plug];
    }
  return moved;
}

/// The synthetic 147-joint character; the rig's outputs (the helpers'
/// channels) must change with the pose.
JobWorkload &jobWorkload() {
  static JobWorkload w = [] {
    JobWorkload w = loadWorkload(RIGC_JOB_CHARACTER_RIGC);
    if (!w.error.empty())
      return w;
    uint32_t outputs = 0;
    const uint32_t moved = outputsMoved(w, outputs);
    // Some outputs only read scale channels, which the animation leaves at 1.
    if (outputs < 134 || moved * 4 < outputs * 3)
      w.error = std::to_string(moved) + " of " + std::to_string(outputs) +
                " rig outputs change with the pose";
    return w;
  }();
  return w;
}

/// examples/world/world.ma as `rigc character` builds it: the arm's 4 joints
/// animated, the other joints helpers driven by constraints and matrix nodes
/// (the rig computes world matrices and decompositions); its outputs must move.
JobWorkload &worldWorkload() {
  static JobWorkload w = [] {
    JobWorkload w = loadWorkload(RIGC_JOB_WORLD_RIGC);
    uint32_t outputs = 0;
    if (w.error.empty() && outputsMoved(w, outputs) * 2 < outputs)
      w.error = "the world character's rig outputs do not change with the pose";
    return w;
  }();
  return w;
}

/// The same scene's skeleton alone (bench/joints_only_scene.py): the same 16
/// joints and 4 animated ones, no rig, so the helpers keep their bind locals.
JobWorkload &worldJointsWorkload() {
  static JobWorkload w = [] {
    JobWorkload w = loadWorkload(RIGC_JOB_WORLD_JOINTS_RIGC);
    if (w.error.empty() && (w.character.jointCount() != worldWorkload().character.jointCount() ||
                            w.character.animatedCount() != worldWorkload().character.animatedCount()))
      w.error = "the world skeleton alone is not the world character's skeleton";
    return w;
  }();
  return w;
}

/// jobWorkload's character with the header's engine byte saying Z-up and
/// column vectors (resealed), and its poses in that convention; before
/// timing, every job must give the Maya-convention job's results converted,
/// bit for bit (the conversion moves and negates, never rounds).
JobWorkload &zUpColumnWorkload() {
  static JobWorkload w = [] {
    JobWorkload w;
    const JobWorkload &maya = jobWorkload();
    if (!maya.error.empty()) {
      w.error = maya.error;
      return w;
    }
    std::vector<uint8_t> bytes = characterBytes();
    bytes[rigc::character_format::kEngineFlagsOffset] =
        rigc::engine_flags::kColumnVectors | rigc::engine_flags::kZUp;
    rigc::format::sealFile(bytes, rigc::character_format::kFileSizeOffset,
                           rigc::character_format::kChecksumOffset);
    if (rigc::CharacterLoadStatus s = rigc::Character::load(bytes, w.character); !s.ok) {
      w.error = "the Z-up column-vector character is refused: " + s.message;
      return w;
    }
    const rigc::EngineBasis basis(w.character.engineConvention());
    const rigc::Character &c = w.character;
    std::vector<Mat4> model(c.jointCount()), mayaModel(c.jointCount());
    std::vector<float> scratch(c.scratchFloats());
    for (const std::vector<Mat4> &mayaPose : maya.poses) {
      std::vector<Mat4> pose;
      for (const Mat4 &m : mayaPose)
        pose.push_back(basis.toEngine(m));
      c.evaluate(pose, model, {}, scratch);
      maya.character.evaluate(mayaPose, mayaModel, {}, scratch);
      for (uint32_t j = 0; j < c.jointCount(); ++j)
        if (const Mat4 expected = basis.toEngine(mayaModel[j]);
            std::memcmp(&expected, &model[j], sizeof(Mat4)) != 0) {
          w.error = "the Z-up column-vector job is not the Maya job converted";
          return w;
        }
      w.poses.push_back(std::move(pose));
    }
    return w;
  }();
  return w;
}

void BM_Job_SingleThread(benchmark::State &state, bool skin, JobWorkload &(*workload)()) {
  JobWorkload &w = workload();
  if (!w.error.empty()) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const rigc::Character &c = w.character;
  std::vector<Mat4> model(c.jointCount()), skinning(skin ? c.jointCount() : 0);
  std::vector<float> scratch(c.scratchFloats());
  uint64_t allocs = 0;
  size_t k = 0;
  bool ok = true;
  CountAllocations counting;
  for (auto _ : state) {
    const std::vector<Mat4> &pose = w.poses[k++ % kPoses];
    const uint64_t before = rigc_bench::allocationCount();
    ok &= c.evaluate(pose, model, skinning, scratch);
    allocs += rigc_bench::allocationCount() - before;
    benchmark::DoNotOptimize(model.data());
    benchmark::ClobberMemory();
  }
  if (!ok)
    state.SkipWithError("a job failed");
  state.counters["joints"] = c.jointCount();
  state.counters["animated"] = c.animatedCount();
  state.counters["expressions"] = c.program().expressionCount();
  state.counters["allocs/iter"] =
      benchmark::Counter(static_cast<double>(allocs), benchmark::Counter::kAvgIterations);
}
BENCHMARK_CAPTURE(BM_Job_SingleThread, single, false, jobWorkload)->Name("BM_Job_SingleThread");
BENCHMARK_CAPTURE(BM_Job_SingleThread, skin, true, jobWorkload)->Name("BM_Job_SingleThreadSkin");
BENCHMARK_CAPTURE(BM_Job_SingleThread, zUp, false, zUpColumnWorkload)
    ->Name("BM_Job_SingleThreadZUpColumn");
BENCHMARK_CAPTURE(BM_Job_SingleThread, world, false, worldWorkload)->Name("BM_Job_World");
BENCHMARK_CAPTURE(BM_Job_SingleThread, worldJoints, false, worldJointsWorkload)
    ->Name("BM_Job_WorldJointsOnly");

/// The crowd of BM_Job_Batch: kBatch characters, each its own outputs, the
/// poses of frame `frame` (character i takes pose (frame + i) % kPoses).
struct BatchCrowd {
  std::vector<std::vector<Mat4>> models, skinning;
  std::vector<rigc::CharacterPose> poses;
  BatchCrowd(const JobWorkload &w, bool skin)
      : models(kBatch, std::vector<Mat4>(w.character.jointCount())),
        skinning(kBatch, std::vector<Mat4>(skin ? w.character.jointCount() : 0)), poses(kBatch) {}
  void setUp(const JobWorkload &w, size_t frame) {
    for (int i = 0; i < kBatch; ++i)
      poses[i] = {w.poses[(frame + i) % kPoses], models[i], skinning[i]};
  }
};

/// Every batch result within docs/rig-format.md's bounds of the scalar job's
/// (3x3 elements 1e-5 of max(1, |x|), translations 1e-5 of the extent).
bool batchMatchesScalar(const JobWorkload &w, BatchCrowd &crowd) {
  const rigc::Character &c = w.character;
  std::vector<Mat4> model(c.jointCount()), skinning(crowd.skinning[0].size());
  std::vector<float> scratch(c.scratchFloats());
  for (int i = 0; i < kBatch; ++i) {
    c.evaluate(crowd.poses[i].animPose, model, skinning, scratch);
    for (const auto &[batch, scalar] : {std::pair(&crowd.models[i], &model), std::pair(&crowd.skinning[i], &skinning)}) {
      double extent = 1;
      for (const Mat4 &m : *scalar)
        extent = std::max({extent, std::fabs(double(m[12])), std::fabs(double(m[13])), std::fabs(double(m[14]))});
      for (size_t j = 0; j < scalar->size(); ++j)
        for (int k = 0; k < 16; ++k)
          if (std::fabs(double((*batch)[j][k]) - (*scalar)[j][k]) >
              1e-5 * (k >= 12 ? extent : std::max(1.0, std::fabs(double((*scalar)[j][k])))))
            return false;
    }
  }
  return true;
}

void BM_Job_Batch(benchmark::State &state, bool skin, JobWorkload &(*workload)()) {
  JobWorkload &w = workload();
  const unsigned width = static_cast<unsigned>(state.range(0));
  if (!w.error.empty() || !rigc::Character::supportsBatchWidth(width)) {
    state.SkipWithError(!w.error.empty() ? w.error.c_str() : "this CPU lacks the width");
    return;
  }
  const rigc::Character &c = w.character;
  BatchCrowd crowd(w, skin);
  std::vector<float> scratch(c.batchScratchFloats(width));
  crowd.setUp(w, 5);
  if (!c.evaluateMany(crowd.poses, scratch, width) || !batchMatchesScalar(w, crowd)) {
    state.SkipWithError("the batch job disagrees with the scalar job");
    return;
  }
  uint64_t allocs = 0;
  size_t frame = 0;
  CountAllocations counting;
  for (auto _ : state) {
    crowd.setUp(w, frame++);
    const uint64_t before = rigc_bench::allocationCount();
    c.evaluateMany(crowd.poses, scratch, width);
    allocs += rigc_bench::allocationCount() - before;
    benchmark::ClobberMemory();
  }
  state.counters["width"] = width;
  state.counters["per_character"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kBatch,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["allocs/iter"] =
      benchmark::Counter(static_cast<double>(allocs), benchmark::Counter::kAvgIterations);
}
BENCHMARK_CAPTURE(BM_Job_Batch, plain, false, jobWorkload)->Name("BM_Job_Batch")->Arg(4)->Arg(8);
BENCHMARK_CAPTURE(BM_Job_Batch, skin, true, jobWorkload)->Name("BM_Job_BatchSkin")->Arg(4)->Arg(8);
BENCHMARK_CAPTURE(BM_Job_Batch, world, false, worldWorkload)->Name("BM_Job_WorldBatch")->Arg(4)->Arg(8);
BENCHMARK_CAPTURE(BM_Job_Batch, worldJoints, false, worldJointsWorkload)
    ->Name("BM_Job_WorldJointsOnlyBatch")
    ->Arg(4)
    ->Arg(8);

/// Times `evaluate(buffer)` on the workload's channels, a fresh pose each
/// iteration copied into the first channels of `buffer`, with allocation and
/// per-expression counters.
template <typename Evaluate>
void timeRigEvaluation(benchmark::State &state, const JobWorkload &w, const rigc::Program &p,
                       std::vector<float> &buffer, Evaluate evaluate) {
  uint64_t allocs = 0;
  size_t k = 0;
  CountAllocations counting;
  for (auto _ : state) {
    const std::vector<float> &in = w.channels[k++ % kPoses];
    std::memcpy(buffer.data(), in.data(), in.size() * sizeof(float));
    const uint64_t before = rigc_bench::allocationCount();
    evaluate(buffer);
    allocs += rigc_bench::allocationCount() - before;
    benchmark::DoNotOptimize(buffer.data());
    benchmark::ClobberMemory();
  }
  state.counters["allocs/iter"] =
      benchmark::Counter(static_cast<double>(allocs), benchmark::Counter::kAvgIterations);
  state.counters["ns/expr"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * p.expressionCount(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Job_Expressions(benchmark::State &state) {
  JobWorkload &w = jobWorkload();
  if (!w.error.empty()) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const rigc::Program &p = w.character.program();
  std::vector<float> channels(p.plugCount());
  timeRigEvaluation(state, w, p, channels, [&p](std::vector<float> &c) { p.evaluateRecursive(c); });
}
BENCHMARK(BM_Job_Expressions);

/// The same on the FastProgram translation, which is what the job runs.
void BM_Job_ExpressionsFast(benchmark::State &state) {
  JobWorkload &w = jobWorkload();
  if (!w.error.empty()) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const rigc::Program &p = w.character.program();
  const rigc::FastProgram fast(p);
  std::vector<float> frame(fast.frameSize());
  fast.initializeFrame(frame);
  // Same results as the recursive VM, before timing.
  for (const std::vector<float> &in : w.channels) {
    std::vector<float> reference = in;
    p.initializeChannels(reference);
    p.evaluateRecursive(reference);
    std::memcpy(frame.data(), in.data(), in.size() * sizeof(float));
    fast.initializeFrame(frame);
    fast.evaluate(frame);
    if (std::memcmp(frame.data(), reference.data(), reference.size() * sizeof(float)) != 0) {
      state.SkipWithError("FastProgram and the recursive VM disagree");
      return;
    }
  }
  timeRigEvaluation(state, w, p, frame, [&fast](std::vector<float> &f) { fast.evaluate(f); });
}
BENCHMARK(BM_Job_ExpressionsFast);

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void runThreadPool(benchmark::State &state, int batch) {
  JobWorkload &w = jobWorkload();
  if (!w.error.empty()) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  const rigc::Character &c = w.character;
  const unsigned threads = static_cast<unsigned>(state.range(0));
  rigc::ThreadPool pool(threads - 1);
  // Each character owns its outputs and scratch, as in a game: separate
  // allocations, so no two jobs write the same cache line.
  std::vector<std::vector<Mat4>> models(batch, std::vector<Mat4>(c.jointCount()));
  std::vector<std::vector<float>> scratch(batch, std::vector<float>(c.scratchFloats()));
  std::vector<rigc::PoseJob> jobs(batch);
  auto setUp = [&](size_t frame) {
    for (int i = 0; i < batch; ++i) {
      jobs[i].character = &c;
      jobs[i].animPose = w.poses[(frame + i) % kPoses];
      jobs[i].renderModel = models[i];
      jobs[i].scratch = scratch[i];
      jobs[i].ok = false;
    }
  };

  // The batch must give each job's single-threaded result bit for bit.
  setUp(3);
  rigc::evaluateBatch(pool, jobs);
  std::vector<Mat4> single(c.jointCount());
  std::vector<float> singleScratch(c.scratchFloats());
  for (int i = 0; i < batch; ++i) {
    c.evaluate(jobs[i].animPose, single, {}, singleScratch);
    if (!jobs[i].ok || std::memcmp(single.data(), models[i].data(), single.size() * sizeof(Mat4))) {
      state.SkipWithError("a batch result differs from the single-threaded job");
      return;
    }
  }

  uint64_t allocs = 0;
  size_t frame = 0;
  CountAllocations counting;
  const double cpu0 = processCpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    setUp(frame++);
    const uint64_t before = rigc_bench::allocationCount();
    rigc::evaluateBatch(pool, jobs);
    allocs += rigc_bench::allocationCount() - before;
    benchmark::ClobberMemory();
  }
  // Process CPU time over wall time: about `threads` when the threads really
  // ran at once, about 1 when the machine had no second core free for them
  // (then per_character cannot scale, whatever the pool does).
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  state.counters["parallelism"] = wall > 0 ? (processCpuSeconds() - cpu0) / wall : 0;
  state.counters["threads"] = threads;
  state.counters["per_character"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * batch,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["allocs/iter"] =
      benchmark::Counter(static_cast<double>(allocs), benchmark::Counter::kAvgIterations);
}
void BM_Job_ThreadPool(benchmark::State &state) { runThreadPool(state, kBatch); }
BENCHMARK(BM_Job_ThreadPool)->Arg(1)->Arg(2)->UseRealTime()->MeasureProcessCPUTime();
// The crowd of issue 18's target: 1000 characters per batch on 1 and 2 threads.
void BM_Job_Crowd1000(benchmark::State &state) { runThreadPool(state, 1000); }
BENCHMARK(BM_Job_Crowd1000)->Arg(1)->Arg(2)->UseRealTime()->MeasureProcessCPUTime();
// Growth: 1, 10 and 100 characters' jobs per batch on one thread; per_character
// should stay flat (each job is independent; only the caches fill up).
void BM_Job_Growth(benchmark::State &state) { runThreadPool(state, static_cast<int>(state.range(1))); }
BENCHMARK(BM_Job_Growth)->Args({1, 1})->Args({1, 10})->Args({1, 100})->UseRealTime()->MeasureProcessCPUTime();

} // namespace
