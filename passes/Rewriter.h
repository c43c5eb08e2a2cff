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
#include <optional>
#include <utility>

namespace rigc::passes {

class Rewriter {
public:
  // Only the body is rebuilt: finishInPlace() leaves the function's name,
  // plug tables and source text where they are, so no rewrite copies strings.
  //
  // The new body begins with the longest prefix of the old one that the
  // rewrite kept as it was (every value up to the first change kept its id
  // and instruction). That prefix is never copied: at() reads it from the
  // old body, only the instructions after it are stored, and finishInPlace()
  // cuts the old body to the prefix and appends them. A rewrite that changes
  // nothing allocates no instructions, and one that changes a value near the
  // end copies only what follows it.
  explicit Rewriter(const ir::Function &old) : old_(old), builder_(out_) {
    map_.assign(old.body.size(), ir::kNoValue);
  }

  const ir::Function &oldFunction() const { return old_; }
  /// An instruction of the body being built; operand ids of `mapped()`
  /// refer to it.
  const ir::Instr &at(ir::ValueId newId) const {
    if (materialized_)
      return out_.body[newId];
    return newId < prefix_ ? old_.body[newId] : out_.body[newId - prefix_];
  }
  /// True while every value defined so far is the old instruction at its
  /// old id (so the mapped form of the next old instruction is itself).
  bool sharesOldPrefix() const { return prefixOpen_; }

  /// The old instruction `v` with its operands replaced by their new ids.
  ir::Instr mapped(ir::ValueId v) const {
    ir::Instr in = old_.body[v];
    for (ir::ValueId &o : in.operands)
      o = map_[o];
    return in;
  }
  void define(ir::ValueId oldId, ir::ValueId newId) {
    if (prefixOpen_ && oldId == prefix_ && newId == prefix_ && out_.body.empty())
      ++prefix_; // the old instruction itself, at its old id
    else
      prefixOpen_ = false;
    map_[oldId] = newId;
  }
  ir::ValueId lookup(ir::ValueId oldId) const { return map_[oldId]; }
  size_t size() const { return (materialized_ ? 0 : prefix_) + out_.body.size(); }
  /// The old id rewriteBottomUp is visiting.
  ir::ValueId current() const { return current_; }
  void setCurrent(ir::ValueId oldId) { current_ = oldId; }
  /// Drops instructions emitted after `size` (a rewrite that was abandoned).
  void truncate(size_t size) {
    if (!materialized_ && size < prefix_)
      materialize();
    out_.body.resize(size - (materialized_ ? 0 : prefix_));
  }

  ir::ValueId emit(ir::Instr in) {
    reserveBody();
    out_.body.push_back(std::move(in));
    return lastId();
  }
  ir::ValueId constant(float v, SourceLoc loc = {}) {
    reserveBody();
    builder_.constant(v, loc);
    return lastId();
  }
  ir::ValueId op(ir::Op op, ir::Operands operands, SourceLoc loc = {}) {
    reserveBody();
    builder_.op(op, std::move(operands), loc);
    return lastId();
  }

  /// The constant a new value holds, if it is a const instruction.
  std::optional<float> constantOf(ir::ValueId newId) const {
    const ir::Instr &in = at(newId);
    if (in.op != ir::Op::Const)
      return std::nullopt;
    return in.imm;
  }
  /// True when `newId` is a const with exactly the bits of `v` (so 0 is not -0).
  bool isConstantBits(ir::ValueId newId, float v) const {
    std::optional<float> c = constantOf(newId);
    return c && std::memcmp(&*c, &v, sizeof(float)) == 0;
  }

  /// Ends the rewrite of `f`, the old function itself: keeps the prefix in
  /// place, moves what follows it in, and maps the outputs.
  void finishInPlace(ir::Function &f) {
    if (materialized_) {
      f.body = std::move(out_.body);
    } else {
      f.body.resize(prefix_);
      f.body.reserve(prefix_ + out_.body.size());
      for (ir::Instr &in : out_.body)
        f.body.push_back(std::move(in));
    }
    for (ir::OutputDecl &o : f.outputs)
      if (o.value != ir::kNoValue)
        o.value = map_[o.value];
  }

private:
  ir::ValueId lastId() const { return static_cast<ir::ValueId>(size() - 1); }
  /// Room for the rest of the body up front, so that references from at()
  /// stay valid while a pattern emits a few values.
  void reserveBody() {
    if (out_.body.capacity() == 0)
      out_.body.reserve(old_.body.size() - std::min(old_.body.size(), prefix_) + 8);
  }
  /// Copies the kept prefix into the new body, which then holds all of it.
  void materialize() {
    if (materialized_)
      return;
    materialized_ = true;
    prefixOpen_ = false;
    std::vector<ir::Instr> body;
    body.reserve(std::max(old_.body.size(), prefix_ + out_.body.size()));
    body.assign(old_.body.begin(), old_.body.begin() + prefix_);
    for (ir::Instr &in : out_.body)
      body.push_back(std::move(in));
    out_.body = std::move(body);
  }

  const ir::Function &old_;
  ir::Function out_; ///< until materialized, its body holds what follows the prefix
  ir::FunctionBuilder builder_;
  std::vector<ir::ValueId> map_;
  ir::ValueId current_ = ir::kNoValue;
  size_t prefix_ = 0;        ///< old values kept in place at the start of the new body
  bool prefixOpen_ = true;   ///< no value has changed yet: the prefix still grows
  bool materialized_ = false;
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
    if (rw.sharesOldPrefix()) {
      // Every earlier value kept its id, so the mapped instruction is the
      // old one itself: offer it without a copy.
      const ir::Instr &in = f.body[v];
      ir::ValueId out = rewrite(rw, in);
      if (out != ir::kNoValue)
        changed = true;
      else if (rw.sharesOldPrefix() && rw.size() == v)
        out = v; // kept, still in place
      else
        out = rw.emit(in); // after what the rewrite emitted and kept
      rw.define(v, out);
      continue;
    }
    ir::Instr in = rw.mapped(v);
    ir::ValueId out = rewrite(rw, static_cast<const ir::Instr &>(in));
    if (out == ir::kNoValue)
      out = rw.emit(std::move(in));
    else
      changed = true;
    rw.define(v, out);
  }
  if (changed)
    rw.finishInPlace(f);
  return changed;
}

} // namespace rigc::passes
