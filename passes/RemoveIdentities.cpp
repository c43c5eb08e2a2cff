//===- RemoveIdentities.cpp - multiply by 1 or 0 and friends ---------------===//
//
// Removes arithmetic that does nothing, or whose result a constant decides:
//
//   exact on every input:            exact for finite inputs only:
//     x * 1 == 1 * x == x              x * 0 == 0 * x == 0
//     x / 1 == x                       x + 0 == 0 + x == x
//     x * -1 == -1 * x == -x           0 - x == -x
//     x / -1 == -x                     madd(a, 0, c) == madd(0, b, c) == c
//     x - 0 == x                       madd(a, b, 0) == a * b
//     x + -0 == -0 + x == x
//     madd(a, 1, c) == a + c           (and msub/nmsub alike)
//
// The right-hand rules are wrong for inf and NaN (inf * 0 is NaN, not 0) or
// change the sign of a zero result (-0 + 0 is +0, not -0), so the pass is
// finite-only; --strict-fp restricts it to the left-hand column. Constants
// compare by value with their sign, so `x * -0` is not `x * 0`. It will NOT
// fold anything all-constant (bake-constants) nor cancel `x - x` (needs x
// finite and distinguishes nothing the rig relies on).
//
//===----------------------------------------------------------------------===//
#include "passes/Pass.h"
#include "passes/Rewriter.h"

namespace rigc::passes {
namespace {

using ir::Op;
using ir::ValueId;

class RemoveIdentities final : public Pass {
public:
  FpContract contract() const override { return FpContract::FiniteOnly; }
  bool usableUnderStrictFp() const override { return true; }

  bool run(ir::Function &f, PassContext &ctx) override {
    finiteRules_ = !ctx.options().strictFp;
    return rewriteBottomUp(f, [&](Rewriter &rw, const ir::Instr &in) { return rewrite(rw, in); });
  }

private:
  Statistic exactRemoved{*this, "exact-identities", "exact identities removed (x*1, x-0, x/1, ...)"};
  Statistic finiteRemoved{*this, "finite-identities", "finite-only identities removed (x*0, x+0, 0-x)"};
  bool finiteRules_ = true;

  ValueId exact(ValueId v) { ++exactRemoved; return v; }
  ValueId finite(ValueId v) { ++finiteRemoved; return v; }

  ValueId rewrite(Rewriter &rw, const ir::Instr &in) {
    auto is = [&](ValueId v, float c) { return rw.isConstantBits(v, c); };
    const auto &o = in.operands;
    switch (in.op) {
    case Op::Mul:
      if (is(o[1], 1.0f)) return exact(o[0]);
      if (is(o[0], 1.0f)) return exact(o[1]);
      if (is(o[1], -1.0f)) return exact(rw.op(Op::Neg, {o[0]}, in.loc));
      if (is(o[0], -1.0f)) return exact(rw.op(Op::Neg, {o[1]}, in.loc));
      if (finiteRules_ && (is(o[0], 0.0f) || is(o[1], 0.0f)))
        return finite(rw.constant(0.0f, in.loc));
      return ir::kNoValue;
    case Op::Div:
      if (is(o[1], 1.0f)) return exact(o[0]);
      if (is(o[1], -1.0f)) return exact(rw.op(Op::Neg, {o[0]}, in.loc));
      return ir::kNoValue;
    case Op::Add:
      if (is(o[1], -0.0f)) return exact(o[0]);
      if (is(o[0], -0.0f)) return exact(o[1]);
      if (finiteRules_ && is(o[1], 0.0f)) return finite(o[0]);
      if (finiteRules_ && is(o[0], 0.0f)) return finite(o[1]);
      return ir::kNoValue;
    case Op::Sub:
      if (is(o[1], 0.0f)) return exact(o[0]);
      if (finiteRules_ && is(o[0], 0.0f)) return finite(rw.op(Op::Neg, {o[1]}, in.loc));
      return ir::kNoValue;
    case Op::MAdd:
    case Op::MSub:
    case Op::NMSub: {
      // a * b combined with c: add for madd, sub (product first) for msub,
      // sub (c first) for nmsub.
      auto combine = [&](ValueId product) {
        if (in.op == Op::MAdd) return rw.op(Op::Add, {product, o[2]}, in.loc);
        if (in.op == Op::MSub) return rw.op(Op::Sub, {product, o[2]}, in.loc);
        return rw.op(Op::Sub, {o[2], product}, in.loc);
      };
      if (is(o[1], 1.0f)) return exact(combine(o[0]));
      if (is(o[0], 1.0f)) return exact(combine(o[1]));
      if (!finiteRules_)
        return ir::kNoValue;
      if (is(o[0], 0.0f) || is(o[1], 0.0f)) {
        if (in.op == Op::MSub) return finite(rw.op(Op::Neg, {o[2]}, in.loc));
        return finite(o[2]);
      }
      if (is(o[2], 0.0f)) {
        ValueId product = rw.op(Op::Mul, {o[0], o[1]}, in.loc);
        if (in.op == Op::NMSub) return finite(rw.op(Op::Neg, {product}, in.loc));
        return finite(product);
      }
      return ir::kNoValue;
    }
    default:
      return ir::kNoValue;
    }
  }
};

} // namespace

std::unique_ptr<Pass> createRemoveIdentities() { return std::make_unique<RemoveIdentities>(); }

} // namespace rigc::passes
