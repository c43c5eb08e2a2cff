//===- fuzz_rigb.cpp - libFuzzer target: the .rigb loader and both VMs -------===//
//
// The runtime never trusts a file (docs/bytecode.md): rigc::Program::load is
// the only way to an evaluable Program, and after it the VMs run unchecked.
// So any buffer load accepts must evaluate without a sanitizer finding on a
// zeroed channel array, with both evaluators: the recursive one (lazy
// selects) and the iterative one (value stack). Their results must also be
// identical bit for bit (any NaN equals any NaN): both compute every
// operation with rigc/OpSemantics.h, in the same order per expression.
//
//===----------------------------------------------------------------------===//
#include "fuzz/FuzzSupport.h"
#include "rigc/Program.h"

#include <bit>
#include <cmath>
#include <span>
#include <vector>

using namespace rigc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  Program p;
  LoadStatus status = Program::load(std::span<const uint8_t>(data, size), p);
  if (!status.ok()) {
    FUZZ_CHECK(p.expressionCount() == 0 && p.plugCount() == 0,
               "a refused buffer left a non-empty program (%s)", status.message.c_str());
    return 0;
  }
  std::vector<float> recursive(p.plugCount(), 0.0f);
  p.initializeChannels(recursive);
  std::vector<float> iterative = recursive;
  p.evaluateRecursive(recursive);
  p.evaluateIterative(iterative);
  for (uint32_t plug = 0; plug < p.plugCount(); ++plug) {
    float a = recursive[plug], b = iterative[plug];
    FUZZ_CHECK(std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b) ||
                   (std::isnan(a) && std::isnan(b)),
               "plug %u: recursive %g, iterative %g", plug, double(a), double(b));
  }
  return 0;
}
