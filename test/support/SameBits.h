// Bit-for-bit float comparison for the GoogleTest units that compare engines.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

namespace rigc::testing {

/// Equal bits; any NaN equals any NaN, since C++ leaves the sign and payload
/// of a propagated NaN to the compiler (it may commute `a + b`).
inline ::testing::AssertionResult sameBits(float expected, float actual) {
  if (std::bit_cast<uint32_t>(expected) == std::bit_cast<uint32_t>(actual) ||
      (std::isnan(expected) && std::isnan(actual)))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "expected " << expected << " (0x" << std::hex
                                       << std::bit_cast<uint32_t>(expected) << ") got " << actual
                                       << " (0x" << std::bit_cast<uint32_t>(actual) << ")";
}

} // namespace rigc::testing
