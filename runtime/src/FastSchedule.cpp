//===- FastSchedule.cpp - levels, groups and hoisting of the translated code ===//
//
// Expressions are put in dependency levels; expressions of one level cannot
// read each other, so reordering them cannot change any value. Per level the
// schedule emits the groups of pure-affine expressions, then the groups of
// compare-and-selects, then everything else in file order (FastProgram.cpp's
// file comment says why). An expression's own groupable instructions that
// read only channels and constants (the arms of a select) are hoisted into
// the level's groups, writing temporaries of their own; an expression left
// with a single compare-and-select joins a group of those. The scalar code
// first takes a compare-and-select of two affine arms of one term count whole
// into a SelArms group, which evaluates only the chosen arm. The scalar code
// hoists a whole level at once (its temporaries are in the caller's frame);
// the batch code's temporaries live in a fixed array on the stack, so it ends
// a chunk of the level (flush) before `hoistLimit` would be passed. The
// scalar code's groups all have a start: a start-less one's is -0.0
// (x*k + -0.0 is x*k bit for bit in the default rounding, +0 and NaN
// included), so half the group kinds, fewer groups and fewer dispatches.
//
//===----------------------------------------------------------------------===//
#include "FastCode.h"

#include <algorithm>
#include <bit>
#include <unordered_map>

namespace rigc::fast {

namespace {

/// The terms of an instruction a group can take: an affine chain of at most
/// kMaxGroupTerms terms, a madd or a mul. 0: not one.
unsigned groupTerms(const Instruction &i) {
  if (i.op == OpAffine)
    return i.chain.termCount <= kMaxGroupTerms ? i.chain.termCount : 0;
  return i.op == OpMAdd || i.op == OpMul ? 1 : 0;
}

/// The start operand of a groupable instruction, or kNoStart.
uint32_t startOf(const Instruction &i) {
  return i.op == OpMAdd ? i.src[2] : i.op == OpAffine ? i.chain.start : kNoStart;
}

/// The (x, k) pairs of a groupable instruction.
const uint32_t *termPairs(const Instruction &i, const std::vector<uint32_t> &terms) {
  return i.op == OpAffine ? &terms[i.chain.firstTerm] : i.src;
}

/// The fastest form: every x a channel, every k and the start a constant,
/// so a record can hold the constants' values themselves.
bool constantCoefficients(const Instruction &i, const std::vector<uint32_t> &terms) {
  const uint32_t *pairs = termPairs(i, terms);
  for (unsigned k = 0; k < groupTerms(i); ++k)
    if ((pairs[2 * k] & kTagMask) != 0 || (pairs[2 * k + 1] & kConstTag) == 0)
      return false;
  const uint32_t start = startOf(i);
  return start == kNoStart || (start & kConstTag) != 0;
}

bool readsTemporary(const Instruction &i, const std::vector<uint32_t> &terms) {
  const uint32_t *pairs = termPairs(i, terms);
  for (unsigned k = 0; k < 2 * groupTerms(i); ++k)
    if (pairs[k] & kTempTag)
      return true;
  const uint32_t start = startOf(i);
  return start != kNoStart && (start & kTempTag);
}

bool isCompareSelect(uint8_t op) {
#define RIGC_COMPARISON(ENUM, MNEMONIC, SHORT, OPERATOR, BYTE, SEM, FLAGS) if (op == OpSel##SHORT) return true;
#include "rigc/Operations.def"
  return false;
}

/// The -0.0 constant's operand, added to the constants unless there.
uint32_t internNegativeZero(std::vector<float> &constants) {
  const uint32_t bits = std::bit_cast<uint32_t>(-0.0f);
  for (uint32_t c = 0; c < constants.size(); ++c)
    if (std::bit_cast<uint32_t>(constants[c]) == bits)
      return kConstTag | c;
  constants.push_back(-0.0f);
  return kConstTag | static_cast<uint32_t>(constants.size() - 1);
}

/// Which group an instruction joins: its terms, start and constant form.
struct GroupKey {
  unsigned terms, start, constant;
  unsigned index() const { return ((terms - 1) * 2 + start) * 2 + constant; }
  static GroupKey ofIndex(unsigned k) { return GroupKey{k / 4 + 1, (k / 2) % 2, k % 2}; }
};
constexpr unsigned kGroupKinds = kMaxGroupTerms * 4;

/// A stack temporary's operand after hoisting, by slot; renamed in program
/// order, as a stack slot may be reused once read.
class Renaming {
public:
  Renaming() {
    for (uint32_t slot = 0; slot <= kMaxStackTemps; ++slot)
      renamed_[slot] = kTempTag | slot;
  }
  void apply(uint32_t &x) const {
    if (x != kNoStart && (x & kTempTag) && (x & ~kTagMask) <= kMaxStackTemps)
      x = renamed_[x & ~kTagMask];
  }
  void set(uint32_t slotOperand, uint32_t to) { renamed_[slotOperand & ~kTagMask] = to; }

private:
  uint32_t renamed_[kMaxStackTemps + 1];
};

class Scheduler {
public:
  /// `startPool`: the constants a -0.0 start for start-less group members
  /// joins (when the first one needs it), or null to keep them start-less.
  Scheduler(std::vector<uint32_t> &terms, uint32_t hoistLimit, bool selectArms,
            std::vector<float> *startPool)
      : terms_(terms), hoistLimit_(hoistLimit), selectArms_(selectArms), startPool_(startPool) {}

  /// Schedules one expression of the current level.
  void add(const std::vector<Instruction> &code) {
    if (code.size() == 1 && groupTerms(code[0]) > 0) {
      members_[keyOf(code[0]).index()].push_back(code[0]);
      ++out_.groupedExpressions;
      return;
    }
    if (selectArms_ && addSelectArms(code))
      return;
    if (hoistedInChunk_ + code.size() > hoistLimit_)
      flush();
    std::vector<Instruction> kept = hoist(code);
    if (kept.size() == 1 && isCompareSelect(kept[0].op)) {
      selects_[kept[0].op].push_back(kept[0]);
      return;
    }
    rest_.insert(rest_.end(), kept.begin(), kept.end());
  }

  /// Ends a chunk: its groups, its compare-and-select groups, the rest.
  void flush() {
    for (unsigned k = 0; k < kGroupKinds; ++k) {
      emitGroup(GroupKey::ofIndex(k), members_[k]);
      members_[k].clear();
    }
    for (unsigned op = 0; op < kOpcodeCount; ++op) {
      emitSelectGroup(op, selects_[op]);
      selects_[op].clear();
    }
    for (unsigned n = 1; n <= kMaxGroupTerms; ++n)
      for (unsigned op = 0; op < kOpcodeCount; ++op) {
        emitArmsGroup(op, n, arms_[n - 1][op]);
        arms_[n - 1][op].clear();
      }
    for (const Instruction &insn : rest_) {
      if (groupTerms(insn) > 0)
        emitGroup(keyOf(insn), {insn});
      else
        out_.code.push_back(insn);
    }
    rest_.clear();
    hoistedInChunk_ = 0;
  }

  Schedule finish() {
    Instruction halt{};
    halt.op = OpHalt;
    out_.code.push_back(halt);
    return std::move(out_);
  }

private:
  /// A group member's start: its own, or -0.0 in the scalar code.
  uint32_t memberStart(const Instruction &i) {
    const uint32_t start = startOf(i);
    if (start != kNoStart || startPool_ == nullptr)
      return start;
    if (zeroStart_ == kNoStart)
      zeroStart_ = internNegativeZero(*startPool_);
    return zeroStart_;
  }

  GroupKey keyOf(const Instruction &i) const {
    return GroupKey{groupTerms(i), startOf(i) != kNoStart || startPool_ != nullptr ? 1u : 0u,
                    constantCoefficients(i, terms_) ? 1u : 0u};
  }

  /// An expression that is a compare-and-select of two affine arms of one
  /// term count, with constant coefficients, comparing channels or
  /// constants: (then arm, else arm, select) in either order. Taken into the
  /// level's SelArms group of its comparison and term count.
  bool addSelectArms(const std::vector<Instruction> &code) {
    if (code.size() != 3 || !isCompareSelect(code[2].op))
      return false;
    const Instruction &sel = code[2];
    const unsigned n = groupTerms(code[0]);
    if (n == 0 || groupTerms(code[1]) != n || ((sel.src[0] | sel.src[1]) & kTempTag))
      return false;
    for (unsigned a = 0; a < 2; ++a)
      if (!constantCoefficients(code[a], terms_) || (code[a].dst & kTempTag) == 0)
        return false;
    const bool inOrder = sel.src[2] == code[0].dst && sel.src[3] == code[1].dst;
    const bool swapped = sel.src[2] == code[1].dst && sel.src[3] == code[0].dst;
    if (code[0].dst == code[1].dst || (!inOrder && !swapped))
      return false;
    // a < b is b > a and a <= b is b >= a, NaN included: fewer groups.
    Instruction normal = sel;
    if (sel.op == OpSelLt || sel.op == OpSelLe) {
      normal.op = sel.op == OpSelLt ? OpSelGt : OpSelGe;
      std::swap(normal.src[0], normal.src[1]);
    }
    arms_[n - 1][normal.op].push_back({normal, code[inOrder ? 0 : 1], code[inOrder ? 1 : 0]});
    return true;
  }

  /// Renames the expression's temporaries and moves its hoistable
  /// instructions into the level's groups; returns the ones left in place.
  std::vector<Instruction> hoist(const std::vector<Instruction> &code) {
    Renaming renaming;
    std::vector<Instruction> kept;
    for (Instruction insn : code) {
      renameOperands(insn, renaming);
      const bool writesTemp = (insn.dst & kTempTag) != 0;
      // (An expression with more hoistable arms than a chunk holds keeps
      // the rest in place: also found by fuzz_differential.)
      if (writesTemp && groupTerms(insn) > 0 && !readsTemporary(insn, terms_) &&
          hoistedInChunk_ < hoistLimit_) {
        const uint32_t slot = insn.dst;
        insn.dst = kTempTag | (kHoistedBase + hoistedInChunk_++);
        out_.hoisted = std::max(out_.hoisted, hoistedInChunk_);
        renaming.set(slot, insn.dst);
        members_[keyOf(insn).index()].push_back(insn);
        continue;
      }
      if (writesTemp)
        renaming.set(insn.dst, insn.dst);
      kept.push_back(insn);
    }
    return kept;
  }

  void renameOperands(Instruction &insn, const Renaming &renaming) {
    if (insn.op != OpAffine) {
      for (unsigned i = 0; i < sourceCount(insn.op); ++i)
        renaming.apply(insn.src[i]);
      return;
    }
    renaming.apply(insn.chain.start);
    // Terms are shared with the other schedule: rename a copy.
    std::vector<uint32_t> pairs(terms_.begin() + insn.chain.firstTerm,
                                terms_.begin() + insn.chain.firstTerm + 2 * insn.chain.termCount);
    bool changed = false;
    for (uint32_t &x : pairs) {
      const uint32_t before = x;
      renaming.apply(x);
      changed |= x != before;
    }
    if (changed) {
      insn.chain.firstTerm = static_cast<uint32_t>(terms_.size());
      terms_.insert(terms_.end(), pairs.begin(), pairs.end());
    }
  }

  /// A group's record: (output, [start], x1, k1, ..., xN, kN).
  void appendRecord(const Instruction &i) {
    out_.groups.push_back(i.dst);
    if (const uint32_t start = memberStart(i); start != kNoStart)
      out_.groups.push_back(start);
    const uint32_t *pairs = termPairs(i, terms_);
    out_.groups.insert(out_.groups.end(), pairs, pairs + 2 * groupTerms(i));
  }

  void emitGroup(const GroupKey &key, const std::vector<Instruction> &members) {
    if (members.empty())
      return;
    Instruction group{};
    group.op = OpGroup;
    group.group = FastProgram::AffineGroup{key.terms, key.start, static_cast<uint32_t>(out_.groups.size()),
                                           static_cast<uint32_t>(members.size()), key.constant};
    for (const Instruction &m : members)
      appendRecord(m);
    out_.code.push_back(group);
  }

  /// A select group's record: (output, lhs, rhs, then, else).
  void emitSelectGroup(unsigned op, const std::vector<Instruction> &members) {
    if (members.empty())
      return;
    Instruction group{};
    group.op = OpSelGroup;
    group.selects = FastProgram::SelectGroup{op, static_cast<uint32_t>(out_.groups.size()),
                                             static_cast<uint32_t>(members.size())};
    for (const Instruction &sel : members) {
      out_.groups.push_back(sel.dst);
      out_.groups.insert(out_.groups.end(), sel.src, sel.src + 4);
    }
    out_.code.push_back(group);
  }

  /// A SelArms record's record: (output, lhs, rhs, then arm, else arm), an
  /// arm (start or kNoStart, x1, k1, ..., xN, kN).
  void emitArmsGroup(unsigned op, unsigned n, const std::vector<std::array<Instruction, 3>> &members) {
    if (members.empty())
      return;
    Instruction group{};
    group.op = OpSelArms;
    group.arms = FastProgram::ArmsGroup{op, n, static_cast<uint32_t>(out_.groups.size()),
                                        static_cast<uint32_t>(members.size())};
    for (const auto &[sel, then, otherwise] : members) {
      out_.groups.insert(out_.groups.end(), {sel.dst, sel.src[0], sel.src[1]});
      for (const Instruction *arm : {&then, &otherwise}) {
        out_.groups.push_back(startOf(*arm));
        const uint32_t *pairs = termPairs(*arm, terms_);
        out_.groups.insert(out_.groups.end(), pairs, pairs + 2 * n);
      }
    }
    out_.code.push_back(group);
  }

  std::vector<uint32_t> &terms_;
  const uint32_t hoistLimit_;
  const bool selectArms_;
  std::vector<float> *const startPool_;
  uint32_t zeroStart_ = kNoStart; ///< -0.0's operand once interned
  /// (select, then arm, else arm) by term count and comparison.
  std::vector<std::array<Instruction, 3>> arms_[kMaxGroupTerms][kOpcodeCount];
  Schedule out_;
  std::vector<Instruction> members_[kGroupKinds];
  std::vector<Instruction> selects_[kOpcodeCount];
  std::vector<Instruction> rest_;
  uint32_t hoistedInChunk_ = 0;
};

} // namespace

std::vector<uint32_t> dependencyLevels(const Program &program) {
  const uint32_t count = program.expressionCount();
  std::vector<uint32_t> level(count, 0);
  std::unordered_map<uint32_t, uint32_t> producer; // output plug -> expression
  for (uint32_t e = 0; e < count; ++e) {
    const ExpressionView view = program.expression(e);
    // The file is in dependency order, so every producer is already known.
    for (uint32_t plug : view.inputPlugs)
      if (auto it = producer.find(plug); it != producer.end())
        level[e] = std::max(level[e], level[it->second] + 1);
    producer.emplace(view.outputPlug, e);
  }
  return level;
}

Schedule schedule(Translation &t, const std::vector<uint32_t> &level, uint32_t hoistLimit,
                  bool selectArms, bool startEveryGroup) {
  Scheduler s(t.terms, hoistLimit, selectArms, startEveryGroup ? &t.constants : nullptr);
  const uint32_t count = static_cast<uint32_t>(level.size());
  const uint32_t maxLevel = count > 0 ? *std::max_element(level.begin(), level.end()) : 0;
  for (uint32_t l = 0; l <= maxLevel && count > 0; ++l) {
    for (uint32_t e = 0; e < count; ++e)
      if (level[e] == l)
        s.add(t.expressions[e]);
    s.flush(); // the next level may read this one's outputs
  }
  return s.finish();
}

} // namespace rigc::fast
