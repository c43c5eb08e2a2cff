//===- NegateRefactor.cpp - fold and cancel unary negation -----------------===//
//
// The frontend lowers every unary minus as `neg`, so `x / -30` divides by
// `neg(const 30)`. This pass folds negation into constants and cancels it
// against the operator around it, bottom-up:
//
//   -(c)        == const -c
//   --x         == x
//   a + -b      == a - b          -a + b  == b - a
//   a - -b      == a + b
//   -a * -b     == a * b          -a / -b == a / b
//   -a * c      == a * -c         c * -a  == -c * a     (c constant)
//   -a / c      == a / -c         c / -a  == -c / a
//   -(x * c)    == x * -c         -(x / c) == x / -c
//
// Every rule is exact: IEEE negation only flips the sign bit and rounding is
// symmetric, so results are the same bits (a NaN may change its sign bit,
// which no operation observes). It will NOT rewrite `-(a - b)` as `b - a` or
// `-a - b` as `-(a + b)`: those differ when the result is zero (+0 vs -0).
//
//===----------------------------------------------------------------------===//
#include "passes/Pass.h"
#include "passes/Rewriter.h"

namespace rigc::passes {
namespace {

using ir::Op;
using ir::ValueId;

class NegateRefactor final : public Pass {
public:
  bool run(ir::Function &f, PassContext &) override {
    return rewriteBottomUp(f, [&](Rewriter &rw, const ir::Instr &in) { return rewrite(rw, in); });
  }

private:
  Statistic constantsNegated{*this, "constants-negated", "negations of a constant folded"};
  Statistic negationsCancelled{*this, "negations-cancelled", "negations absorbed by an operator"};

  static bool isNeg(const Rewriter &rw, ValueId v) { return rw.at(v).op == Op::Neg; }
  static ValueId negated(const Rewriter &rw, ValueId v) { return rw.at(v).operands[0]; }
  /// A new const holding -c, for an operand known to be a const.
  ValueId negatedConstant(Rewriter &rw, ValueId c, SourceLoc loc) {
    return rw.constant(-*rw.constantOf(c), loc);
  }

  /// The value `in` becomes, or kNoValue to keep it.
  ValueId rewrite(Rewriter &rw, const ir::Instr &in) {
    const auto &ops = in.operands;
    switch (in.op) {
    case Op::Neg: {
      ValueId x = ops[0];
      if (rw.constantOf(x)) {
        ++constantsNegated;
        return negatedConstant(rw, x, in.loc);
      }
      if (isNeg(rw, x)) {
        ++negationsCancelled;
        return negated(rw, x);
      }
      const Op innerOp = rw.at(x).op;
      if (innerOp != Op::Mul && innerOp != Op::Div)
        return ir::kNoValue;
      // Copies of the operands: emitting below may reallocate the body.
      const ValueId a = rw.at(x).operands[0], b = rw.at(x).operands[1];
      if (rw.constantOf(b)) {
        ++negationsCancelled;
        ValueId k = negatedConstant(rw, b, in.loc);
        return rw.op(innerOp, {a, k}, in.loc);
      }
      if (innerOp == Op::Mul && rw.constantOf(a)) {
        ++negationsCancelled;
        ValueId k = negatedConstant(rw, a, in.loc);
        return rw.op(Op::Mul, {k, b}, in.loc);
      }
      return ir::kNoValue;
    }
    case Op::Add:
      if (isNeg(rw, ops[1])) {
        ++negationsCancelled;
        return rw.op(Op::Sub, {ops[0], negated(rw, ops[1])}, in.loc);
      }
      if (isNeg(rw, ops[0])) {
        ++negationsCancelled;
        return rw.op(Op::Sub, {ops[1], negated(rw, ops[0])}, in.loc);
      }
      return ir::kNoValue;
    case Op::Sub:
      if (isNeg(rw, ops[1])) {
        ++negationsCancelled;
        return rw.op(Op::Add, {ops[0], negated(rw, ops[1])}, in.loc);
      }
      return ir::kNoValue;
    case Op::Mul:
    case Op::Div: {
      bool neg0 = isNeg(rw, ops[0]), neg1 = isNeg(rw, ops[1]);
      if (neg0 && neg1) {
        ++negationsCancelled;
        return rw.op(in.op, {negated(rw, ops[0]), negated(rw, ops[1])}, in.loc);
      }
      if (neg0 && rw.constantOf(ops[1])) {
        ++negationsCancelled;
        return rw.op(in.op, {negated(rw, ops[0]), negatedConstant(rw, ops[1], in.loc)}, in.loc);
      }
      if (neg1 && rw.constantOf(ops[0])) {
        ++negationsCancelled;
        return rw.op(in.op, {negatedConstant(rw, ops[0], in.loc), negated(rw, ops[1])}, in.loc);
      }
      return ir::kNoValue;
    }
    default:
      return ir::kNoValue;
    }
  }
};

} // namespace

std::unique_ptr<Pass> createNegateRefactor() { return std::make_unique<NegateRefactor>(); }

} // namespace rigc::passes
