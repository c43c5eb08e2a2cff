//===- FuseMadd.cpp - add/sub of a mul becomes one ternary op -------------===//
//
// The seed talk's bytecode has ternary nodes for a product combined with a
// third value; this pass forms them, bottom-up, checking the FIRST operand of
// an add or sub before the second (the order the talk's worked examples show):
//
//   add(mul(a,b), c) == madd(a, b, c)
//   add(c, mul(a,b)) == madd(a, b, c)     only if c is not itself a mul
//   sub(mul(a,b), c) == msub(a, b, c)
//   sub(c, mul(a,b)) == nmsub(a, b, c)    only if c is not itself a mul
//
// Exact: madd, msub and nmsub round the product and then the sum, once each,
// exactly like the two instructions they replace (no FMA contraction; see
// rigc/OpSemantics.h). A mul with other users stays for them; the fused op
// repeats the product, which is what a tree-shaped bytecode does anyway. It
// will NOT look through neg (negate-refactor has removed it) or reorder sums
// to find more products (affine-canon does that at -O2).
//
//===----------------------------------------------------------------------===//
#include "passes/Pass.h"
#include "passes/Rewriter.h"

namespace rigc::passes {
namespace {

using ir::Op;
using ir::ValueId;

class FuseMadd final : public Pass {
public:
  bool run(ir::Function &f, PassContext &) override {
    return rewriteBottomUp(f, [&](Rewriter &rw, const ir::Instr &in) -> ValueId {
      if (in.op != Op::Add && in.op != Op::Sub)
        return ir::kNoValue;
      ValueId lhs = in.operands[0], rhs = in.operands[1];
      const bool lhsMul = rw.at(lhs).op == Op::Mul, rhsMul = rw.at(rhs).op == Op::Mul;
      if (!lhsMul && !rhsMul)
        return ir::kNoValue;
      const ir::Operands product = rw.at(lhsMul ? lhs : rhs).operands;
      ValueId other = lhsMul ? rhs : lhs;
      Op fused = in.op == Op::Add ? Op::MAdd : (lhsMul ? Op::MSub : Op::NMSub);
      ++(fused == Op::MAdd ? madds : fused == Op::MSub ? msubs : nmsubs);
      return rw.op(fused, {product[0], product[1], other}, in.loc);
    });
  }

private:
  Statistic madds{*this, "madd", "add of a mul fused into madd"};
  Statistic msubs{*this, "msub", "sub of a mul (first) fused into msub"};
  Statistic nmsubs{*this, "nmsub", "sub of a mul (second) fused into nmsub"};
};

} // namespace

std::unique_ptr<Pass> createFuseMadd() { return std::make_unique<FuseMadd>(); }

} // namespace rigc::passes
