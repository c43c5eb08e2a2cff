//===- Rewriter.h - rebuild a function through a value map -----------------===//
//
// Most passes rewrite bottom-up: they walk the old body in order, look at each
// instruction with its operands already rewritten, and either emit it (maybe
// changed) or map it to a value that already exists. Rewriter keeps the old
// id -> new id map and the new body, so a pattern can inspect the operands it
// matches (`at(id)`) in their rewritten form. Values the new outputs do not
// reach are left for dce; the rebuild itself never reorders.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <optional>
#include <utility>

namespace rigc::passes {

class Rewriter {
public:
  explicit Rewriter(const ir::Function &old) : old_(old), builder_(out_) {
    out_.name = old.name;
    out_.inputs = old.inputs;
    out_.outputs = old.outputs;
    out_.loc = old.loc;
    out_.source = old.source;
    map_.assign(old.body.size(), ir::kNoValue);
  }

  const ir::Function &oldFunction() const { return old_; }
  /// The function being built; operand ids of `mapped()` refer to it.
  const ir::Function &newFunction() const { return out_; }
  const ir::Instr &at(ir::ValueId newId) const { return out_.body[newId]; }

  /// The old instruction `v` with its operands replaced by their new ids.
  ir::Instr mapped(ir::ValueId v) const {
    ir::Instr in = old_.body[v];
    for (ir::ValueId &o : in.operands)
      o = map_[o];
    return in;
  }
  void define(ir::ValueId oldId, ir::ValueId newId) { map_[oldId] = newId; }
  ir::ValueId lookup(ir::ValueId oldId) const { return map_[oldId]; }
  size_t size() const { return out_.body.size(); }
  /// The old id rewriteBottomUp is visiting.
  ir::ValueId current() const { return current_; }
  void setCurrent(ir::ValueId oldId) { current_ = oldId; }
  /// Drops instructions emitted after `size` (a rewrite that was abandoned).
  void truncate(size_t size) { out_.body.resize(size); }

  ir::ValueId emit(ir::Instr in) {
    out_.body.push_back(std::move(in));
    return static_cast<ir::ValueId>(out_.body.size() - 1);
  }
  ir::ValueId constant(float v, SourceLoc loc = {}) { return builder_.constant(v, loc); }
  ir::ValueId op(ir::Op op, std::vector<ir::ValueId> operands, SourceLoc loc = {}) {
    return builder_.op(op, std::move(operands), loc);
  }

  /// The constant a new value holds, if it is a const instruction.
  std::optional<float> constantOf(ir::ValueId newId) const {
    const ir::Instr &in = out_.body[newId];
    if (in.op != ir::Op::Const)
      return std::nullopt;
    return in.imm;
  }
  /// True when `newId` is a const with exactly the bits of `v` (so 0 is not -0).
  bool isConstantBits(ir::ValueId newId, float v) const {
    std::optional<float> c = constantOf(newId);
    return c && std::memcmp(&*c, &v, sizeof(float)) == 0;
  }

  /// Maps the outputs and returns the rebuilt function.
  ir::Function finish() {
    for (ir::OutputDecl &o : out_.outputs)
      if (o.value != ir::kNoValue)
        o.value = map_[o.value];
    return std::move(out_);
  }

private:
  const ir::Function &old_;
  ir::Function out_;
  ir::FunctionBuilder builder_;
  std::vector<ir::ValueId> map_;
  ir::ValueId current_ = ir::kNoValue;
};

/// The common driver: walks `f` in body order, offers each instruction (with
/// rewritten operands) to `rewrite(Rewriter&, const ir::Instr&)`, which
/// returns the value it becomes or kNoValue to keep it as it is. Replaces
/// `f` and returns true when any instruction was rewritten.
template <class RewriteFn> bool rewriteBottomUp(ir::Function &f, RewriteFn &&rewrite) {
  Rewriter rw(f);
  bool changed = false;
  for (ir::ValueId v = 0; v < f.body.size(); ++v) {
    rw.setCurrent(v);
    ir::Instr in = rw.mapped(v);
    ir::ValueId out = rewrite(rw, static_cast<const ir::Instr &>(in));
    if (out == ir::kNoValue)
      out = rw.emit(std::move(in));
    else
      changed = true;
    rw.define(v, out);
  }
  if (changed)
    f = rw.finish();
  return changed;
}

/// Structural equality (same op, immediates and structurally equal operands;
/// constants by bits) with a memo, so that DAGs with heavy sharing compare in
/// time proportional to the pairs visited rather than the paths through them.
class StructuralEquality {
public:
  explicit StructuralEquality(const ir::Function &f) : f_(f) {}

  bool operator()(ir::ValueId a, ir::ValueId b) {
    if (a == b)
      return true;
    auto key = std::minmax(a, b);
    auto it = memo_.find(key);
    if (it != memo_.end())
      return it->second;
    const ir::Instr &x = f_.body[a], &y = f_.body[b];
    bool equal = x.op == y.op && x.operands.size() == y.operands.size();
    if (equal && x.op == ir::Op::Const)
      equal = std::memcmp(&x.imm, &y.imm, sizeof(float)) == 0;
    else if (equal && x.op == ir::Op::Input)
      equal = x.index == y.index;
    for (size_t i = 0; equal && i < x.operands.size(); ++i)
      equal = (*this)(x.operands[i], y.operands[i]);
    memo_[key] = equal;
    return equal;
  }

private:
  const ir::Function &f_;
  std::map<std::pair<ir::ValueId, ir::ValueId>, bool> memo_;
};

/// Use counts of the values the outputs reach (dead users do not count).
inline std::vector<unsigned> liveUseCounts(const ir::Function &f) {
  std::vector<char> live(f.body.size(), 0);
  std::vector<unsigned> uses(f.body.size(), 0);
  for (const ir::OutputDecl &o : f.outputs)
    if (o.value < f.body.size()) {
      live[o.value] = 1;
      ++uses[o.value];
    }
  for (size_t i = f.body.size(); i-- > 0;) {
    if (!live[i])
      continue;
    for (ir::ValueId v : f.body[i].operands) {
      live[v] = 1;
      ++uses[v];
    }
  }
  return uses;
}

} // namespace rigc::passes
