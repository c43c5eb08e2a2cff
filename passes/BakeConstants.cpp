//===- BakeConstants.cpp - fold all-constant subexpressions ----------------===//
//
// Every instruction whose operands are all constants becomes one constant,
// bottom-up, so a whole all-constant subtree collapses into a single const:
//
//   op(c1, ..., cn)  == const evaluateOp(op, c1, ..., cn)
//   e.g. 1 / 30 == 0.033333335,   sin(0) == 0,   3 > 2 ? 4 : 5 == 4
//
// Built-ins fold too (clamp, linstep, pow, sind, ...). Folding calls
// ir::evaluateOp, the interpreter's own evaluation, so a folded constant has
// the bits the unoptimized program would compute: the pass is exact on every
// input, NaN and infinity included. It will NOT fold anything that reads an
// input, even where the result is known (`x * 0`, `x - x`): that is
// remove-identities' job, and only for finite inputs.
//
//===----------------------------------------------------------------------===//
#include "ir/Interpreter.h"
#include "passes/Pass.h"
#include "passes/Rewriter.h"

namespace rigc::passes {
namespace {

using ir::Op;
using ir::ValueId;

class BakeConstants final : public Pass {
public:
  bool run(ir::Function &f, PassContext &) override {
    return rewriteBottomUp(f, [&](Rewriter &rw, const ir::Instr &in) -> ValueId {
      if (in.op == Op::Const || in.op == Op::Input)
        return ir::kNoValue;
      std::vector<float> values;
      for (ValueId o : in.operands) {
        std::optional<float> c = rw.constantOf(o);
        if (!c)
          return ir::kNoValue;
        values.push_back(*c);
      }
      ++folded;
      return rw.constant(ir::evaluateOp(in.op, values), in.loc);
    });
  }

private:
  Statistic folded{*this, "folded", "all-constant instructions folded into a const"};
};

} // namespace

std::unique_ptr<Pass> createBakeConstants() { return std::make_unique<BakeConstants>(); }

} // namespace rigc::passes
