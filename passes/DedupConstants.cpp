//===- DedupConstants.cpp - one const instruction per value ----------------===//
//
// Replaces every const instruction by the first const with the same bits:
//
//   %a = const 0.5 ; ... ; %b = const 0.5    == every use of %b uses %a
//
// Bits, not values: 0 and -0 stay two constants, and so do NaNs with different
// payloads. Exact. It will NOT share anything but constants (that is cse),
// nor delete the duplicates' uses' dead leftovers beyond the consts themselves
// (dce does that).
//
//===----------------------------------------------------------------------===//
#include "passes/Pass.h"
#include "passes/Rewriter.h"

#include <cstring>
#include <unordered_map>

namespace rigc::passes {
namespace {

using ir::Op;
using ir::ValueId;

class DedupConstants final : public Pass {
public:
  bool run(ir::Function &f, PassContext &) override {
    std::unordered_map<uint32_t, ValueId> byBits;
    return rewriteBottomUp(f, [&](Rewriter &rw, const ir::Instr &in) -> ValueId {
      if (in.op != Op::Const)
        return ir::kNoValue;
      uint32_t bits = 0;
      std::memcpy(&bits, &in.imm, sizeof bits);
      auto [it, inserted] = byBits.emplace(bits, static_cast<ValueId>(rw.size()));
      if (inserted)
        return ir::kNoValue;
      ++merged;
      return it->second;
    });
  }

private:
  Statistic merged{*this, "merged", "duplicate constants merged"};
};

} // namespace

std::unique_ptr<Pass> createDedupConstants() { return std::make_unique<DedupConstants>(); }

} // namespace rigc::passes
