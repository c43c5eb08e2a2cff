//===- fuzz_rigb.cpp - libFuzzer target: the .rigb loader and every evaluator ===//
//
// The runtime never trusts a file (docs/bytecode.md): rigc::Program::load is
// the only way to an evaluable Program, and after it the VMs run unchecked.
// Every input is loaded twice: as it is (almost always refused by its size
// or its CRC-32C, which random bytes do not match), and with its size and
// checksum fields set to match its bytes, as a hostile file would have them,
// so the verifier behind the checksum is fuzzed as before.
// So any buffer load accepts must evaluate without a sanitizer finding on a
// zeroed channel array, with both evaluators: the recursive one (lazy
// selects) and the iterative one (value stack). Their results must also be
// identical bit for bit (any NaN equals any NaN): both compute every
// operation with rigc/OpSemantics.h, in the same order per expression. The
// load-time translation (rigc/FastProgram.h) must give the same bits too, in
// its scalar form and in every batch width the machine has, with each lane's
// inputs different (the channels get a value derived from the plug and lane).
//
//===----------------------------------------------------------------------===//
#include "fuzz/FuzzSupport.h"
#include "rigc/FastProgram.h"
#include "rigc/Program.h"

#include <bit>
#include <cmath>
#include <span>
#include <vector>

using namespace rigc;

namespace {

/// Loads and, when it loads, evaluates `bytes` on every engine.
void loadAndEvaluate(std::span<const uint8_t> bytes) {
  Program p;
  LoadStatus status = Program::load(bytes, p);
  if (!status.ok()) {
    FUZZ_CHECK(p.expressionCount() == 0 && p.plugCount() == 0,
               "a refused buffer left a non-empty program (%s)", status.message.c_str());
    return;
  }
  auto same = [](float a, float b) {
    return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b) || (std::isnan(a) && std::isnan(b));
  };
  // Inputs: zero in lane 0 (the plain case), small distinct values elsewhere.
  auto inputValue = [](uint32_t plug, unsigned lane) {
    return lane == 0 ? 0.0f : float(int(plug % 7) - 3) * 0.5f + float(lane);
  };
  const FastProgram fast(p);
  constexpr unsigned kLanes = 8;
  std::vector<std::vector<float>> expected(kLanes);
  for (unsigned lane = 0; lane < kLanes; ++lane) {
    std::vector<float> recursive(p.plugCount());
    for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
      recursive[plug] = inputValue(plug, lane);
    p.initializeChannels(recursive);
    std::vector<float> iterative = recursive;
    std::vector<float> frame(fast.frameSize());
    fast.initializeFrame(frame);
    std::copy(recursive.begin(), recursive.end(), frame.begin());
    p.evaluateRecursive(recursive);
    p.evaluateIterative(iterative);
    fast.evaluate(frame);
    for (uint32_t plug = 0; plug < p.plugCount(); ++plug) {
      FUZZ_CHECK(same(recursive[plug], iterative[plug]), "lane %u plug %u: recursive %g, iterative %g",
                 lane, plug, double(recursive[plug]), double(iterative[plug]));
      FUZZ_CHECK(same(recursive[plug], frame[plug]), "lane %u plug %u: recursive %g, fast %g", lane,
                 plug, double(recursive[plug]), double(frame[plug]));
    }
    expected[lane] = std::move(recursive);
  }
  for (unsigned width : {4u, 8u}) {
    if (!FastProgram::supportsBatchWidth(width))
      continue;
    std::vector<float> block(size_t(p.plugCount()) * width);
    for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
      for (unsigned lane = 0; lane < width; ++lane)
        block[size_t(plug) * width + lane] = inputValue(plug, lane);
    fast.initializeBlock(block, width);
    fast.evaluateBlock(block, width);
    for (uint32_t plug = 0; plug < p.plugCount(); ++plug)
      for (unsigned lane = 0; lane < width; ++lane)
        FUZZ_CHECK(same(expected[lane][plug], block[size_t(plug) * width + lane]),
                   "width %u lane %u plug %u: recursive %g, batch %g", width, lane, plug,
                   double(expected[lane][plug]), double(block[size_t(plug) * width + lane]));
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  std::span<const uint8_t> bytes(data, size);
  loadAndEvaluate(bytes);
  if (size >= format::kHeaderSize) {
    std::vector<uint8_t> sealed(data, data + size);
    format::sealFile(sealed, format::kFileSizeOffset, format::kChecksumOffset);
    loadAndEvaluate(sealed);
  }
  return 0;
}
