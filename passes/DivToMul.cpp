//===- DivToMul.cpp - division by a constant becomes a multiplication ------===//
//
// Division is the slow operation on every target the seed talk ran on, and
// most rig divisions are by a literal (`.I[0] / -30`). This pass rewrites
//
//   x / c  == x * (1/c)        c a constant; 1/c folded with ir::evaluateOp
//
// and leaves a division by anything else as `div`, warning at the source
// location of the division: "division by a non-constant is slow; ..."
// [-Wdivision], a warning off by default (support/Warnings.def).
//
// Numerics: x * (1/c) rounds twice where x / c rounds once, so the result may
// differ from the division by about one unit in the last place (relative
// 2^-23). Infinities, NaN and zero signs come out the same, including c = 0
// (x * inf), c = inf (x * 0) and c = NaN. It does NOT rewrite when c or 1/c
// is subnormal (1/c would overflow or lose bits, far beyond 1 ulp). Under
// --strict-fp it rewrites only when 1/c is exact, i.e. c = +-2^k with 1/c a
// normal float, where the result is bit-identical. It will NOT touch `idiv`
// (MEL int division truncates).
//
//===----------------------------------------------------------------------===//
#include "ir/Interpreter.h"
#include "passes/Pass.h"
#include "passes/Rewriter.h"

#include <cmath>

namespace rigc::passes {
namespace {

using ir::Op;
using ir::ValueId;

/// True when 1/c is exactly representable, so x * (1/c) == x / c bit for bit.
bool hasExactReciprocal(float c) {
  if (!std::isnormal(c))
    return false;
  int exponent = 0;
  if (std::fabs(std::frexp(c, &exponent)) != 0.5f)
    return false;
  return std::isnormal(1.0f / c);
}

/// True when x * (1/c) is within about 1 ulp of x / c for every x, and the
/// same for infinities and NaN.
bool hasCloseReciprocal(float c) {
  if (!std::isfinite(c) || c == 0.0f)
    return true;
  return std::isnormal(c) && std::isnormal(1.0f / c);
}

class DivToMul final : public Pass {
public:
  FpContract contract() const override { return FpContract::Inexact; }
  bool usableUnderStrictFp() const override { return true; }

  bool run(ir::Function &f, PassContext &ctx) override {
    bool strict = ctx.options().strictFp;
    return rewriteBottomUp(f, [&](Rewriter &rw, const ir::Instr &in) -> ValueId {
      if (in.op != Op::Div)
        return ir::kNoValue;
      std::optional<float> divisor = rw.constantOf(in.operands[1]);
      if (!divisor) {
        ++divisionsKept;
        ctx.warn(Warning::Division, in.loc, "division by a non-constant is slow; it stays a 'div' (multiply by a "
                         "constant reciprocal where the divisor is known)");
        return ir::kNoValue;
      }
      if (strict ? !hasExactReciprocal(*divisor) : !hasCloseReciprocal(*divisor))
        return ir::kNoValue;
      ++divisionsRewritten;
      float one = 1.0f, c = *divisor;
      ValueId reciprocal = rw.constant(ir::evaluateOp(Op::Div, std::vector<float>{one, c}), in.loc);
      return rw.op(Op::Mul, {in.operands[0], reciprocal}, in.loc);
    });
  }

private:
  Statistic divisionsRewritten{*this, "divisions-rewritten", "divisions by a constant made multiplications"};
  Statistic divisionsKept{*this, "divisions-kept", "divisions by a non-constant left as div"};
};

} // namespace

std::unique_ptr<Pass> createDivToMul() { return std::make_unique<DivToMul>(); }

} // namespace rigc::passes
