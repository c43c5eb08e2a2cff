//===- FastProgramTest.cpp - the load-time fast paths against the plain VM --===//
//
// A FastProgram (scalar linear code, affine chains, and the 4- and 8-lane
// batch kernels) must give exactly the bits of Program::evaluateRecursive on
// the same channels. Rigs here are built the way rigc builds real ones: source
// text in the whole language (test/support/RandomExpr.h), lowered, optimized
// at -O0/-O1/-O2, written as .rigb and loaded by the verifier; expressions
// read shared input plugs and each other's outputs. Inputs include the values
// where vector and scalar code could part ways: NaN, infinities, -0, ties.
//
//===----------------------------------------------------------------------===//
#include "backend/RigFile.h"
#include "frontend/Frontend.h"
#include "ir/AnimCurve.h"
#include "ir/Interpreter.h"
#include "ir/Rig.h"
#include "rigc/FastProgram.h"
#include "rigc/Program.h"
#include "test/support/Encodable.h"
#include "test/support/RandomExpr.h"
#include "test/support/ReadModule.h"
#include "test/support/RunPipeline.h"

#include "test/support/SameBits.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <functional>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

using namespace rigc;
using rigc::testing::sameBits;

namespace {

std::vector<uint8_t> rigFile(const ir::Module &m) {
  SourceManager sm;
  std::ostringstream text;
  DiagnosticEngine diag(sm, text);
  std::vector<uint8_t> bytes;
  EXPECT_TRUE(backend::writeRigFile(m, bytes, diag)) << text.str();
  return bytes;
}

Program loadModule(const ir::Module &m) {
  const std::vector<uint8_t> bytes = rigFile(m);
  Program p;
  LoadStatus s = Program::load(bytes, p);
  EXPECT_TRUE(s.ok()) << loadErrorName(s.error) << ": " << s.message;
  return p;
}

/// Runs -O`level` over `rig` and loads it through the runtime's verifier.
Program optimizeAndLoad(ir::Module &rig, int level) {
  std::string errors;
  if (!rigc::testing::runLevel(rig, level, errors))
    ADD_FAILURE() << "-O" << level << ": " << errors;
  return loadModule(rig);
}

/// Internal-form texts -> a rig: expression e's .I[n] reads "in.<n>" or,
/// now and then, an earlier expression's output; its .O[k] writes "e<e>.o<k>".
ir::Module rigFromSources(const std::vector<std::string> &sources, std::mt19937_64 &rng,
                          bool exactInputs = false) {
  ir::Module rig;
  std::vector<std::string> outputs;
  for (size_t e = 0; e < sources.size(); ++e) {
    ir::Module one;
    std::string errors;
    EXPECT_TRUE(frontend::compileInternalText(sources[e], one, &errors, "e" + std::to_string(e)))
        << errors << "\n" << sources[e];
    ir::Function f = std::move(one.functions.at(0));
    for (size_t n = 0; n < f.inputs.size(); ++n)
      f.inputs[n].plug = exactInputs ? "in." + std::to_string(n)
                         : (!outputs.empty() && rng() % 4 == 0)
                             ? outputs[rng() % outputs.size()]
                             : "in." + std::to_string(n + rng() % 3);
    for (size_t k = 0; k < f.outputs.size(); ++k) {
      f.outputs[k].plug = "e" + std::to_string(e) + ".o" + std::to_string(k);
      outputs.push_back(f.outputs[k].plug);
    }
    rig.functions.push_back(std::move(f));
  }
  return rig;
}

const float kSpecial[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.5f, 10.0f, 25.0f,
                                   std::numeric_limits<float>::infinity(),
                                   -std::numeric_limits<float>::infinity(),
                                   std::numeric_limits<float>::quiet_NaN(), 1e-40f, 3e38f};
constexpr size_t kNumSpecial = std::size(kSpecial);

float interestingValue(std::mt19937_64 &rng) {
  if (rng() % 5 == 0)
    return kSpecial[rng() % std::size(kSpecial)];
  return std::uniform_real_distribution<float>(-120.0f, 120.0f)(rng);
}

/// Runs `p` with the recursive VM, the scalar FastProgram and every batch
/// width this machine supports on `poses` (channel arrays), and compares.
void checkPoses(const Program &p, std::vector<std::vector<float>> poses, const std::string &what) {
  const FastProgram fast(p);
  ASSERT_GE(fast.frameSize(), p.plugCount());
  const size_t kPoses = poses.size();
  std::vector<std::vector<float>> expected = poses;
  for (auto &channels : expected)
    p.evaluateRecursive(channels);

  // Scalar: the frame's first plugCount floats are the channels.
  for (size_t k = 0; k < kPoses; ++k) {
    std::vector<float> frame(fast.frameSize(), 12345.0f);
    fast.initializeFrame(frame);
    for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
      if (!p.isOutput(plug))
        frame[plug] = poses[k][plug];
    fast.evaluate(frame);
    for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
      ASSERT_TRUE(sameBits(expected[k][plug], frame[plug]))
          << what << ": scalar, pose " << k << ", plug " << p.plugName(plug);
  }

  for (unsigned width : {4u, 8u}) {
    if (!FastProgram::supportsBatchWidth(width))
      continue;
    // Exactly the channels: the batch kernel keeps nothing else in a block.
    std::vector<float> block(size_t(p.plugCount()) * width, -777.0f);
    fast.initializeBlock(block, width);
    for (size_t first = 0; first < kPoses; first += width) {
      for (unsigned lane = 0; lane < width; ++lane)
        fast.packLane(poses[(first + lane) % kPoses], block, width, lane);
      fast.evaluateBlock(block, width);
      for (unsigned lane = 0; lane < width; ++lane) {
        std::vector<float> channels(p.plugCount());
        fast.unpackLane(block, width, lane, channels);
        for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
          ASSERT_TRUE(sameBits(expected[(first + lane) % kPoses][plug], channels[plug]))
              << what << ": width " << width << ", pose " << (first + lane) % kPoses << ", plug "
              << p.plugName(plug);
      }
    }
  }
}

/// checkPoses on 8 random poses (inputs uniform, now and then a special value).
void checkRig(const Program &p, std::mt19937_64 &rng, const std::string &what) {
  std::vector<std::vector<float>> poses(8, std::vector<float>(p.plugCount()));
  for (auto &pose : poses) {
    p.initializeChannels(pose);
    for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
      if (!p.isOutput(plug))
        pose[plug] = interestingValue(rng);
  }
  checkPoses(p, std::move(poses), what);
}

} // namespace

/// A random source whose unoptimized outputs fit the bytecode (the optimized
/// ones are no larger); `tooBig` counts the ones drawn and left out.
std::string randomEncodableSource(std::mt19937_64 &rng, unsigned &tooBig) {
  for (;;) {
    std::string source = rigc::testing::randomExpressionSource(rng, 1 + unsigned(rng() % 5), 4);
    ir::Module one;
    std::string errors;
    if (frontend::compileInternalText(source, one, &errors) &&
        !rigc::testing::encodable(one.functions.at(0)))
      ++tooBig;
    else
      return source; // rigFromSources reports a source that does not compile
  }
}

TEST(FastProgram, RandomRigsAtEveryLevelMatchTheRecursiveVm) {
  std::mt19937_64 rng(2026);
  unsigned drawn = 0, tooBig = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<std::string> sources;
    const unsigned expressions = 1 + unsigned(rng() % 8);
    for (unsigned e = 0; e < expressions; ++e, ++drawn)
      sources.push_back(randomEncodableSource(rng, tooBig));
    for (int level = 0; level <= 2; ++level) {
      ir::Module rig = rigFromSources(sources, rng);
      const std::string what = "trial " + std::to_string(trial) + " -O" + std::to_string(level);
      Program p = optimizeAndLoad(rig, level);
      if (p.expressionCount() == 0 && !rig.functions.empty())
        continue;
      checkRig(p, rng, what);
    }
  }
  EXPECT_LT(tooBig, drawn / 10) << tooBig << " of " << drawn << " sources too big to encode";
}

TEST(FastProgram, EveryOperationOnSpecialValues) {
  // One expression per built-in and operator, on inputs that include NaN,
  // infinities and signed zeros: the vector forms of min, max, clamp, the
  // comparisons and the selects must treat them as the scalar code does, and
  // the scalar group of `.I[0] * .I[1]` (start-less, so given -0.0) must keep
  // the products' bits, -0 and +0 included.
  const char *const kBodies[] = {
      ".I[0] + .I[1]", ".I[0] - .I[1]", ".I[0] * .I[1]", ".I[0] / .I[1]", "-.I[0]",
      ".I[0] % .I[1]", "min(.I[0], .I[1])", "max(.I[0], .I[1])", "clamp(.I[0], .I[1], .I[2])",
      "abs(.I[0])", "sign(.I[0])", ".I[0] == .I[1]", ".I[0] != .I[1]", ".I[0] < .I[1]",
      ".I[0] <= .I[1]", ".I[0] > .I[1]", ".I[0] >= .I[1]", ".I[0] && .I[1]", ".I[0] || .I[1]",
      "!.I[0]", ".I[0] ? .I[1] : .I[2]", ".I[0] < .I[1] ? .I[2] : .I[0]",
      "sqrt(.I[0])", "sin(.I[0])", "cosd(.I[0])", "pow(.I[0], .I[1])", "floor(.I[0])",
      "linstep(.I[0], .I[1], .I[2])", "smoothstep(.I[0], .I[1], .I[2])",
      "hermite(.I[0], .I[1], .I[2], .I[0], .I[1])", "atan2d(.I[0], .I[1])",
      ".I[0] * 0.5 + .I[1] * -0.25 + .I[2] / 3 + 1.5", ".I[0] * .I[1]", ".I[0]", "7.5"};
  std::mt19937_64 rng(11);
  std::vector<std::string> sources;
  for (const char *body : kBodies)
    sources.push_back(std::string(".O[0] = ") + body + ";");
  for (int level = 0; level <= 2; ++level) {
    ir::Module rig = rigFromSources(sources, rng, /*exactInputs=*/true);
    Program p = optimizeAndLoad(rig, level);
    // Every combination of special values on in.0, in.1, in.2.
    const uint32_t in[3] = {p.findPlug("in.0"), p.findPlug("in.1"), p.findPlug("in.2")};
    ASSERT_NE(in[2], Program::kNoPlug);
    std::vector<std::vector<float>> poses;
    for (size_t k = 0; k < kNumSpecial * kNumSpecial * kNumSpecial; ++k) {
      std::vector<float> pose(p.plugCount());
      p.initializeChannels(pose);
      pose[in[0]] = kSpecial[k % kNumSpecial];
      pose[in[1]] = kSpecial[k / kNumSpecial % kNumSpecial];
      pose[in[2]] = kSpecial[k / (kNumSpecial * kNumSpecial)];
      poses.push_back(std::move(pose));
    }
    checkPoses(p, std::move(poses), "-O" + std::to_string(level));
  }
}

TEST(FastProgram, AffineExpressionsAreGroupedAndConstantsShared) {
  // A sum of three scaled channels plus an offset is one affine chain after
  // -O2 (madd(z, k3, madd(y, k2, madd(x, k1, c)))); `x * 0.5` is a mul. Pure
  // affine expressions of one level are grouped by term count and start: here
  // a group of one 3-term chain with a start, and one of two 1-term muls.
  // Two expressions using the same constant share its frame slot.
  std::mt19937_64 rng(3);
  ir::Module rig = rigFromSources({".O[0] = 2.5 + .I[0]/10 + .I[1]/-30 + (.I[2] - 4)/8;",
                                   ".O[0] = .I[0] * 0.5;", ".O[0] = .I[1] * 0.5;"},
                                  rng, /*exactInputs=*/true);
  Program p = optimizeAndLoad(rig, 2);
  const FastProgram fast(p);
  EXPECT_EQ(fast.groupCount(), 2u);
  EXPECT_EQ(fast.groupedExpressionCount(), 3u);
  EXPECT_EQ(fast.affineChainCount(), 0u);
  EXPECT_EQ(fast.instructionCount(), 3u); // two groups and the final halt
  uint32_t stored = 0;
  for (uint32_t e = 0; e < p.expressionCount(); ++e)
    stored += static_cast<uint32_t>(p.expression(e).constants.size());
  EXPECT_EQ(stored, 6u); // as stored, per expression: 4 + 1 + 1
  // Frame: the plugs, the 5 distinct constants, -0.0 (the muls' group's start:
  // the scalar code's groups all have one), and one temporary (the chain's
  // inner madds hold it before they are merged; roots write their channels).
  EXPECT_EQ(fast.frameSize(), p.plugCount() + 5u + 1u + 1u);
  checkRig(p, rng, "grouped");
}

TEST(FastProgram, LongChainsAndSelectsStayInstructions) {
  // Six terms are more than a group takes: one Affine instruction. The arms
  // of the compare-and-select read only channels and constants, so the scalar
  // code hoists them into the level's groups (a 2-term chain with a start, a
  // madd) writing temporaries of their own, and the select, left alone, forms
  // a group of compare-and-selects.
  std::mt19937_64 rng(4);
  ir::Module rig = rigFromSources(
      {".O[0] = 1 + .I[0]/2 + .I[1]/3 + .I[2]/4 + .I[3]/5 + .I[4]/6 + .I[5]/7;",
       "if (.I[0] > 10) .O[0] = .I[0]/3 + .I[1]/5 - 2; else .O[0] = .I[1]/7 + 1;"},
      rng, /*exactInputs=*/true);
  Program p = optimizeAndLoad(rig, 2);
  const FastProgram fast(p);
  EXPECT_EQ(fast.groupCount(), 2u);
  EXPECT_EQ(fast.groupedExpressionCount(), 0u);
  EXPECT_EQ(fast.affineChainCount(), 1u); // the 6-term sum
  EXPECT_EQ(fast.instructionCount(), 5u); // two groups, the selects' group, the sum, halt
  for (int round = 0; round < 50; ++round)
    checkRig(p, rng, "long chains, round " + std::to_string(round));
}

TEST(FastProgram, SelectsOfAffineArmsRunOnlyTheChosenArm) {
  // Each select's arms are affine chains of one term count with constant
  // coefficients, so the scalar code keeps each expression whole in a SelArms
  // group of its comparison and term count, evaluating only the chosen arm:
  // e0 and e1 (2 terms; e1's < is its operands swapped under >, and its then
  // arm has no start, so -0.0 stands in), e2 (1 term, a mul against a madd;
  // <= becomes >=). No affine groups: two SelArms groups, e0+e1 and e2, and
  // the halt. NaN and the infinities among the inputs reach the comparisons.
  std::mt19937_64 rng(9);
  ir::Module rig = rigFromSources(
      {"if (.I[0] > 10) .O[0] = .I[0]/4 + .I[1]/8 - 2; else .O[0] = .I[1]/2 + .I[2]*3 + 1;",
       "if (.I[0] < .I[1]) .O[0] = .I[0]*2 + .I[1]*4; else .O[0] = .I[2]*0.25 + .I[0]*8 + 5;",
       "if (.I[1] <= 0) .O[0] = .I[2]*3; else .O[0] = .I[0]*-5 + 7;"},
      rng, /*exactInputs=*/true);
  Program p = optimizeAndLoad(rig, 2);
  const FastProgram fast(p);
  EXPECT_EQ(fast.groupCount(), 0u);
  EXPECT_EQ(fast.instructionCount(), 3u);
  for (int round = 0; round < 50; ++round)
    checkRig(p, rng, "select arms, round " + std::to_string(round));
}

TEST(FastProgram, GroupsRespectDependencies) {
  // e1 reads e0's output and e2 reads e1's: three levels, so three groups in
  // order. Were they one group in file order, or e1 ran before e0, e1 would
  // read e0's init value and differ from the recursive VM.
  ir::Module rig;
  const char *const kSources[] = {".O[0] = .I[0] * 0.5 + 1;", ".O[0] = .I[0] * 2 + 3;",
                                  ".O[0] = .I[0] * 3 + .I[1] * 4;", ".O[0] = .I[0] * 8 + 1;"};
  const char *const kInputs[][2] = {{"in.0", ""}, {"e0.o0", ""}, {"e1.o0", "in.1"}, {"in.1", ""}};
  for (int e = 0; e < 4; ++e) {
    ir::Module one;
    std::string errors;
    ASSERT_TRUE(frontend::compileInternalText(kSources[e], one, &errors, "e" + std::to_string(e)))
        << errors;
    ir::Function f = std::move(one.functions.at(0));
    for (size_t n = 0; n < f.inputs.size(); ++n)
      f.inputs[n].plug = kInputs[e][n];
    f.outputs[0].plug = "e" + std::to_string(e) + ".o0";
    f.outputs[0].init = -100.0f;
    rig.functions.push_back(std::move(f));
  }
  Program p = optimizeAndLoad(rig, 2);
  const FastProgram fast(p);
  // Level 0: e0 and e3 (madd, same shape: one group); level 1: e1; level 2: e2.
  EXPECT_EQ(fast.groupCount(), 3u);
  EXPECT_EQ(fast.groupedExpressionCount(), 4u);
  std::mt19937_64 rng(5);
  for (int round = 0; round < 20; ++round)
    checkRig(p, rng, "dependent groups, round " + std::to_string(round));
}

TEST(FastProgram, ManySelectsInOneLevel) {
  // 300 compare-and-select expressions of one level hoist 600 arms: more than
  // the batch code keeps at once (its temporaries are a fixed array), so its
  // level is cut into chunks, each with its own groups; the scalar code takes
  // the level whole. Both must still give the VM's bits.
  std::mt19937_64 rng(6);
  std::vector<std::string> sources;
  const char *const kCompare[] = {">", ">=", "<", "<=", "==", "!="};
  for (int e = 0; e < 300; ++e)
    sources.push_back("if (.I[0] " + std::string(kCompare[e % 6]) + " " + std::to_string(e % 7 - 3) +
                      ") .O[0] = .I[1]/" + std::to_string(e % 5 + 2) + " + " + std::to_string(e) +
                      "; else .O[0] = .I[2]*" + std::to_string(e % 9 + 1) + " - 1;");
  ir::Module rig = rigFromSources(sources, rng, /*exactInputs=*/true);
  Program p = optimizeAndLoad(rig, 2);
  ASSERT_EQ(p.expressionCount(), 300u);
  for (int round = 0; round < 4; ++round)
    checkRig(p, rng, "many selects, round " + std::to_string(round));
}

TEST(FastProgram, OneExpressionWithMoreArmsThanABatchChunk) {
  // The largest of 80 selects (a balanced tree of max, which no pass
  // reassociates, so within the depth limit) has 160 hoistable arms in one
  // expression, more than a batch chunk holds
  // (128): the arms beyond it stay in place. fuzz_differential found the
  // overflow this tests for.
  std::function<std::string(int, int)> sum = [&](int lo, int hi) -> std::string {
    if (hi - lo == 1)
      return "(.I[0] > " + std::to_string(lo % 11 - 5) + " ? .I[1]/" + std::to_string(lo % 7 + 2) +
             " + " + std::to_string(lo) + " : .I[2]*" + std::to_string(lo % 5 + 1) + " - 1)";
    const int mid = (lo + hi) / 2;
    return "max(" + sum(lo, mid) + ", " + sum(mid, hi) + ")";
  };
  std::mt19937_64 rng(8);
  ir::Module rig = rigFromSources({".O[0] = " + sum(0, 80) + ";"}, rng, /*exactInputs=*/true);
  Program p = optimizeAndLoad(rig, 2);
  ASSERT_EQ(p.expressionCount(), 1u);
  for (int round = 0; round < 4; ++round)
    checkRig(p, rng, "160 arms, round " + std::to_string(round));
}

TEST(FastProgram, EmptyProgram) {
  Program empty;
  const FastProgram fast(empty);
  EXPECT_EQ(fast.frameSize(), 0u);
  std::vector<float> frame;
  fast.initializeFrame(frame);
  fast.evaluate(frame); // nothing to do, and nothing read
  for (unsigned width : {4u, 8u})
    if (FastProgram::supportsBatchWidth(width))
      fast.evaluateBlock(frame, width);
  EXPECT_FALSE(FastProgram::supportsBatchWidth(1));
  if (FastProgram::batchWidth() != 0) {
    EXPECT_TRUE(FastProgram::supportsBatchWidth(FastProgram::batchWidth()));
  }
}

// Issue 15's vector example (examples/vectors.expr in internal form): the frontend lowers the
// vectors to scalars, so FastProgram, scalar and batch, must give the recursive VM's bits at
// every level, at the hand-worked pose of test/eval/vectors-example.test and at random ones.
TEST(FastProgram, TheVectorExampleMatchesTheVmAtEveryLevel) {
  const std::vector<std::string> sources = {
      "vector $p = <<.I[0], .I[1], .I[2]>>; vector $q = <<.I[3], .I[4], .I[5]>>;\n"
      ".O[0] = mag($p - $q) / 10; .O[1] = rad_to_deg(angle($p, $q));\n"
      "vector $n = unit($p ^ $q); .O[2] = $n.x; .O[3] = $n.y; .O[4] = $n.z;\n"};
  std::mt19937_64 rng(15);
  for (int level = 0; level <= 2; ++level) {
    ir::Module rig = rigFromSources(sources, rng, /*exactInputs=*/true);
    Program p = optimizeAndLoad(rig, level);
    std::vector<float> hand(p.plugCount());
    p.initializeChannels(hand);
    const float pose[] = {2, -1, 1, 1, 1, 2};
    for (size_t n = 0; n < std::size(pose); ++n)
      hand[p.findPlug("in." + std::to_string(n))] = pose[n];
    checkPoses(p, {hand}, "example -O" + std::to_string(level));
    checkRig(p, rng, "example -O" + std::to_string(level));
  }
}

namespace {

/// examples/hero/hero.ma (issue 16's example: an expression, every utility node and a driven
/// key of every tangent type and infinity) read and lowered as `rigc compile` does.
ir::Module heroRig() {
  ir::Module rig;
  std::string errors;
  EXPECT_TRUE(rigc::testing::readModule(RIGC_SOURCE_DIR "/examples/hero/hero.ma", rig, errors))
      << errors;
  return rig;
}

/// 8 channel arrays for the hero rig `p` whose drivers (a = L_arm.rotateZ, b =
/// L_forearm.rotateY, s = spine.translateY) differ in every pose: pose 0 is the README's frame,
/// the others move each driver across keys, key ends and infinities; pose 2's a is NaN. Any
/// other input gets a value of its own per pose.
std::vector<std::vector<float>> heroPoses(const Program &p) {
  const float drivers[][3] = {{40, -30, 12},  {0, 0, 0},       {std::nanf(""), 10, 3},
                              {75, 45, 20},   {-12.5f, 5, 30}, {30, -60, 25},
                              {5.25f, 95, 1}, {-90, 2.5f, 60}};
  const char *const names[] = {"L_arm.rotateZ", "L_forearm.rotateY", "spine.translateY"};
  std::vector<std::vector<float>> poses;
  for (size_t k = 0; k < std::size(drivers); ++k) {
    std::vector<float> pose(p.plugCount());
    p.initializeChannels(pose);
    for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
      if (!p.isOutput(plug))
        pose[plug] = float(k) * 1.5f - 2.0f;
    for (size_t d = 0; d < std::size(names); ++d) {
      const uint32_t plug = p.findPlug(names[d]);
      EXPECT_NE(plug, Program::kNoPlug) << names[d];
      if (plug != Program::kNoPlug)
        pose[plug] = drivers[k][d];
    }
    poses.push_back(std::move(pose));
  }
  return poses;
}

/// How many of `p`'s outputs are NaN in `channels`.
int nanOutputs(const Program &p, const std::vector<float> &channels) {
  int n = 0;
  for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
    n += p.isOutput(plug) && std::isnan(channels[plug]);
  return n;
}

} // namespace

// Issue 16's example scene (its curves, utility nodes and expression): FastProgram scalar and
// every batch width give the recursive VM's bits at every level, lane by lane. The poses differ
// in every driver, so a lane reading another's channels would differ; pose 2's NaN makes
// outputs NaN in its lane and none in poses 1 and 3 (checked on the VM's values), so NaN
// reaching a neighbour lane would fail checkPoses.
TEST(FastProgram, TheHeroSceneMatchesTheVmAtEveryLevel) {
  std::mt19937_64 rng(16);
  for (int level = 0; level <= 2; ++level) {
    ir::Module rig = heroRig();
    ASSERT_FALSE(rig.functions.empty());
    Program p = optimizeAndLoad(rig, level);
    const std::string what = "hero -O" + std::to_string(level);
    const std::vector<std::vector<float>> poses = heroPoses(p);
    std::vector<std::vector<float>> expected = poses;
    for (auto &channels : expected)
      p.evaluateRecursive(channels);
    EXPECT_GT(nanOutputs(p, expected[2]), 0) << what;
    EXPECT_EQ(nanOutputs(p, expected[1]) + nanOutputs(p, expected[3]), 0) << what;
    checkPoses(p, poses, what);
    checkRig(p, rng, what);
  }
}

namespace {

/// The curves of CurvesOnSpecialAndDenseInputs: every infinity mode, Hermite,
/// step and weighted Bezier segments, one key.
std::vector<ir::AnimCurve> engineCurves() {
  using T = ir::TangentType;
  auto make = [](std::vector<std::pair<double, double>> keys, T type, curve::Infinity pre,
                 curve::Infinity post, bool weighted = false) {
    ir::AnimCurve c;
    for (auto [t, v] : keys) {
      ir::CurveKey k;
      k.time = t;
      k.value = v;
      k.in = k.out = type;
      k.inX = 2, k.inY = 1, k.outX = 1.5, k.outY = -0.5;
      c.keys.push_back(k);
    }
    c.pre = pre;
    c.post = post;
    c.weighted = weighted;
    return c;
  };
  const std::vector<std::pair<double, double>> keys = {{-3, 1}, {0, 0}, {2.5, 4}, {7, 3.25}};
  return {make(keys, T::Auto, curve::CycleRelative, curve::Oscillate),
          make(keys, T::Spline, curve::Cycle, curve::Linear),
          make(keys, T::Step, curve::Linear, curve::Constant),
          make(keys, T::Fixed, curve::Oscillate, curve::CycleRelative, /*weighted=*/true),
          make(keys, T::Clamped, curve::Constant, curve::Cycle, /*weighted=*/true),
          make({{1, 5}}, T::Flat, curve::Cycle, curve::Linear)};
}

} // namespace

TEST(FastProgram, CurvesOnSpecialAndDenseInputs) {
  // One expression per curve on in.0, and one curve of a curve plus in.1 (a
  // curve's input computed, not read): the interpreter, both VMs and the
  // FastProgram's scalar and batch code must agree bit for bit, at every -O.
  ir::Module rig;
  const std::vector<ir::AnimCurve> curves = engineCurves();
  for (size_t i = 0; i <= curves.size(); ++i) {
    ir::Function &f = rig.functions.emplace_back();
    f.name = "curve" + std::to_string(i);
    f.inputs = {{"in.0"}, {"in.1"}};
    ir::FunctionBuilder b(f);
    ir::ValueId y;
    if (i < curves.size()) {
      y = b.table(ir::Op::Curve, ir::resolveCurve(curves[i]), b.input(0));
    } else {
      const ir::ValueId inner = b.table(ir::Op::Curve, ir::resolveCurve(curves[0]), b.input(0));
      y = b.table(ir::Op::Curve, ir::resolveCurve(curves[3]),
                  b.op(ir::Op::Add, {inner, b.input(1)}));
    }
    f.outputs.push_back({"out" + std::to_string(i) + ".tx", 0.0f, y});
  }
  std::vector<float> xs(std::begin(kSpecial), std::end(kSpecial));
  for (float x = -25.0f; x <= 25.0f; x += 0.37f)
    xs.push_back(x);
  for (float x : {-3.0f, 0.0f, 2.5f, 7.0f, -13.0f, 17.0f, 21.5f}) // key times, period ends
    xs.push_back(x);
  for (int level = 0; level <= 2; ++level) {
    ir::Module optimized = rig;
    Program p = optimizeAndLoad(optimized, level);
    const uint32_t in0 = p.findPlug("in.0"), in1 = p.findPlug("in.1");
    ASSERT_NE(in1, Program::kNoPlug);
    std::vector<std::vector<float>> poses;
    for (size_t k = 0; k < xs.size(); ++k) {
      std::vector<float> pose(p.plugCount());
      p.initializeChannels(pose);
      pose[in0] = xs[k];
      pose[in1] = kSpecial[k % kNumSpecial];
      poses.push_back(pose);
      // The interpreter on the IR the program was compiled from (fold-curves
      // makes a one-key curve a constant at -O2, finite inputs only), and the
      // iterative VM.
      std::vector<float> recursive = pose, iterative = pose;
      p.evaluateRecursive(recursive);
      p.evaluateIterative(iterative);
      for (const ir::Function &f : optimized.functions) {
        const float want = ir::interpret(f, std::vector<float>{xs[k], pose[in1]})[0];
        const uint32_t out = p.findPlug(f.outputs[0].plug);
        ASSERT_TRUE(sameBits(want, recursive[out])) << f.name << " -O" << level << " x " << xs[k];
        ASSERT_TRUE(sameBits(want, iterative[out])) << f.name << " -O" << level << " x " << xs[k];
      }
    }
    checkPoses(p, std::move(poses), "curves -O" + std::to_string(level));
  }
}

namespace {

/// A .rigb of one curve whose table floats are distinctive (no other constant
/// shares their bits), so a test can find one in the pool and damage it.
std::vector<uint8_t> curveFile() {
  ir::Module m;
  ir::Function &f = m.functions.emplace_back();
  f.name = "c";
  f.inputs = {{"in.0"}};
  ir::FunctionBuilder b(f);
  // 3 keys, cycle with offset / oscillate, times 1.25 3.75 9.5, values 101 202 303.
  const std::vector<float> table = {3, 4, 5, 0, 0, 0, 1.25f, 3.75f, 9.5f, 101, 202, 303,
                                    0, 0, 40.4f, 101, 0, 0, 17.75f, 202};
  f.outputs.push_back({"out.tx", 0.0f, b.table(ir::Op::Curve, table, b.input(0))});
  std::string message;
  EXPECT_TRUE(ir::checkOpTable(ir::Op::Curve, table, message)) << message;
  return rigFile(m);
}

/// Replaces the one pool float `from` by `to` and reseals the file.
std::vector<uint8_t> damaged(std::vector<uint8_t> file, float from, float to) {
  uint8_t a[4], b[4];
  std::memcpy(a, &from, 4);
  std::memcpy(b, &to, 4);
  size_t found = 0, at = 0;
  for (size_t i = format::kHeaderSize; i + 4 <= file.size(); ++i)
    if (std::memcmp(&file[i], a, 4) == 0)
      ++found, at = i;
  EXPECT_EQ(found, 1u) << from;
  std::memcpy(&file[at], b, 4);
  format::sealFile(file, format::kFileSizeOffset, format::kChecksumOffset);
  return file;
}

std::string loadMessage(const std::vector<uint8_t> &file) {
  Program p;
  const LoadStatus s = Program::load(file, p);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.error, LoadError::BadCode) << s.message;
  return s.message;
}

} // namespace

TEST(Program, CorruptCurveTablesAreRefused) {
  const std::vector<uint8_t> good = curveFile();
  Program p;
  ASSERT_TRUE(Program::load(good, p).ok());
  std::vector<float> channels(p.plugCount());
  channels[p.findPlug("in.0")] = 1.25f; // at a key: its value
  p.evaluateRecursive(channels);
  EXPECT_EQ(channels[p.findPlug("out.tx")], 101.0f);
  // A count that is not whole, times out of order, a NaN time, a count whose
  // table runs past the expression's constants.
  EXPECT_NE(loadMessage(damaged(good, 3.0f, 2.5f)).find("key count must be a whole number"),
            std::string::npos);
  EXPECT_NE(loadMessage(damaged(good, 3.75f, 0.5f)).find("not strictly increasing at key 1"),
            std::string::npos);
  EXPECT_NE(loadMessage(damaged(good, 1.25f, NAN)).find("is not finite"), std::string::npos);
  const std::string past = loadMessage(damaged(good, 3.0f, 60.0f));
  EXPECT_NE(past.find("code byte 0 (0x7c) (curve of the table at .c[0]): a curve of 60 keys needs"),
            std::string::npos) << past;
  EXPECT_NE(past.find("only 20 are left in the constant table"), std::string::npos) << past;
}
