//===- Float32.h - does a number survive the runtime's float32? -------------===//
//
// The runtime computes in float32, but the readers parse numbers as doubles
// (strtod, nlohmann::json). A double whose magnitude rounds past FLT_MAX
// becomes infinity when it is stored; every reader asks fitsFloat32 first and
// reports the number instead (docs/language.md, "Numbers").
//
// The test is a comparison, not a cast and a check: converting an
// out-of-range double to float is undefined behaviour in C++.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <cmath>

namespace rigc {

/// The smallest magnitude that rounds to infinity in float32 (round to
/// nearest even): 2^128 - 2^103, halfway between FLT_MAX and 2^128.
inline constexpr double kFloat32Overflow = 0x1.ffffffp+127;

/// True when `v` is finite and rounds to a finite float32 (values just past
/// FLT_MAX round down to it).
inline bool fitsFloat32(double v) { return std::fabs(v) < kFloat32Overflow; }

} // namespace rigc
