//===- Printer.h - textual IR --------------------------------------------===//
//
// The textual form (specified in docs/ir.md):
//
//   expr @LeftBack_AUTO_translateZ("LeftShoulder.rotateX") -> ("LeftBack_AUTO.translateZ" init 10) {
//     %0 = input 0
//     %1 = const 70
//     %2 = div %0, %1
//     %3 = const 10
//     %4 = add %3, %2
//     output 0, %4
//   }
//
// Values are numbered %0, %1, ... in body order. Numbers are printed with the
// fewest digits that read back as the same float32 (`inf`, `-inf`, `nan`,
// `-0`). Functions are separated by one blank line. parse(print(m)) == m and
// print(parse(text)) == text for everything this printer produces.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"

#include <iosfwd>
#include <string>

namespace rigc::ir {

std::string print(const Function &f);
std::string print(const Module &m);
void print(const Module &m, std::ostream &os);

/// Shortest decimal spelling of a float32 that reads back to the same bits:
/// the fewest significant digits (1..9) that strtof maps back to `v`, in fixed
/// notation when 1e-5 <= |v| < 1e16 ("70", "-12", "0.05", "0.00001") and as
/// `d.ddde[-]X` otherwise ("1e-6", "3.4028235e38"); "inf", "-inf", "nan", "-0".
/// Every NaN prints as "nan" (the payload is not kept).
std::string formatFloat(float v);

} // namespace rigc::ir
