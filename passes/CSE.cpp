//===- CSE.cpp - share identical instructions -----------------------------===//
//
// Gives every distinct computation one instruction: two instructions with the
// same op, the same immediate (constant bits, input index) and the same
// operands become one, bottom-up, so whole repeated subtrees collapse (the
// frontend lowers each if/else arm, and each use of an input, separately).
//
//   op(a, b) ; op(a, b)     == one op(a, b) used twice
//   add(a, b) ; add(b, a)   == one add(a, b)   (commutative ops)
//
// Exact: every op is a pure function of its operands. Commutativity is used
// only where it is exact for NaN and signed zero too (add, mul, cmpeq, cmpne,
// and, or, hypot), never for min and max (min(NaN, 1) is 1, min(1, NaN) NaN).
// It works within one function; it will NOT share across expressions.
//
//===----------------------------------------------------------------------===//
#include "passes/Pass.h"
#include "passes/Rewriter.h"

#include <cstring>
#include <map>
#include <tuple>

namespace rigc::passes {
namespace {

using ir::Op;
using ir::ValueId;

bool exactlyCommutative(Op op) {
  return ir::isCommutative(op) && op != Op::Min && op != Op::Max;
}

class CommonSubexpressions final : public Pass {
public:
  bool run(ir::Function &f, PassContext &) override {
    std::map<std::tuple<Op, uint32_t, uint32_t, std::vector<ValueId>>, ValueId> seen;
    return rewriteBottomUp(f, [&](Rewriter &rw, const ir::Instr &in) -> ValueId {
      uint32_t bits = 0;
      std::memcpy(&bits, &in.imm, sizeof bits);
      std::vector<ValueId> operands = in.operands;
      if (exactlyCommutative(in.op) && operands.size() == 2 && operands[1] < operands[0])
        std::swap(operands[0], operands[1]);
      auto key = std::make_tuple(in.op, in.op == Op::Const ? bits : 0u,
                                 in.op == Op::Input ? in.index : 0u, std::move(operands));
      auto found = seen.find(key);
      if (found != seen.end()) {
        ++shared;
        return found->second;
      }
      // Not rewritten: the driver emits it; it will land at the next id.
      seen.emplace(std::move(key), static_cast<ValueId>(rw.size()));
      return ir::kNoValue;
    });
  }

private:
  Statistic shared{*this, "shared", "instructions replaced by an identical earlier one"};
};

} // namespace

std::unique_ptr<Pass> createCommonSubexpressions() {
  return std::make_unique<CommonSubexpressions>();
}

} // namespace rigc::passes
