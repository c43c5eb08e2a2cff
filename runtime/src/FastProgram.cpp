//===- FastProgram.cpp - translating a Program into linear register code -----===//
//
// Translation (once, at load): each expression's prefix tree is walked in the
// order the VMs evaluate it (operands left to right) and every operation node
// becomes one Instruction whose operands are frame indices: an input leaf is
// the plug's channel, a constant leaf the frame slot of its bit pattern
// (shared across the rig), an inner result a temporary. Temporaries are
// allocated as a stack (a tree's values die in the order they were made), so
// an expression needs at most its stack depth of them and every expression
// reuses the same few slots. The root's instruction writes the output channel
// itself; a root that is a leaf becomes a Move.
//
// One peephole, the affine fast path: an instruction `t = madd(x, k, s)` or
// `t = mul(x, k)` whose only use is the addend of the next instruction
// `u = madd(y, j, t)` is merged with it into one Affine chain
// `u = ((x*k + s) + y*j)`, and so on, evaluated in one dispatch:
//
//     acc = start ? madd(x0, k0, start) : mul(x0, k0)
//     acc = madd(x_i, k_i, acc)                       for i = 1 .. n-1
//
// which is the same operations in the same order, so the same bits. This is
// the shape of most rig expressions after -O2 (a sum of scaled channels).
//
// Grouping: an expression that is nothing but one affine chain of 1 to 4 terms
// (or one madd or mul) is not dispatched on its own. Expressions are put in
// dependency levels (level = 1 + the highest level of the expressions whose
// outputs it reads; expressions of one level cannot read each other), and the
// pure-affine expressions of a level with the same number of terms and the
// same start form one Group instruction: a tight loop over their records
// (output, start, x1, k1, ..., xn, kn) with n known at compile time. Levels
// run in order; within a level, groups first, then the other expressions in
// file order. Reordering independent expressions cannot change any value.
//
// Scalar evaluation dispatches with computed goto where the compiler has it
// (GCC, Clang) and a switch otherwise; batch evaluation uses the compiler's
// vector extensions, compiled once for AVX2 (target attribute) and once for
// the baseline 128-bit vectors, and picked at run time. Operations without a
// vector form here run lane by lane through rigc/OpSemantics.h.
//
//===----------------------------------------------------------------------===//
#include "rigc/FastProgram.h"

#include "rigc/OpSemantics.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <unordered_map>

namespace rigc {

namespace {

enum Opcode : uint8_t {
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL) Op##NAME,
#define RIGC_SELECT(NAME, BYTE, MNEMONIC, IR_OP) Op##NAME,
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP) Op##NAME,
#include "rigc/Opcodes.def"
  OpMove,   ///< dst = src[0]
  OpAffine, ///< an affine chain (see the file comment)
  OpGroup,  ///< src: terms (1..4), has start (0/1), first record, record count, constant (0/1)
  // The scalar code's groups, one opcode per (terms, start, constant) so each
  // has its own unrolled loop and its own dispatch: OpGroupFirst + index.
  // Index (terms-1)*4 + start*2 + constant; C: constants inline, S: a start.
  OpG1, OpG1C, OpG1S, OpG1SC, OpG2, OpG2C, OpG2S, OpG2SC,
  OpG3, OpG3C, OpG3S, OpG3SC, OpG4, OpG4C, OpG4S, OpG4SC,
  OpGroupFirst = OpG1,
  OpGroupLast = OpG4SC,
  OpSelGroup, ///< src: the compare-and-select's Opcode, -, first record, record count
  OpHalt,   ///< end of the code
  kOpcodeCount
};

constexpr uint8_t kNoOpcode = 0xFF;
constexpr uint32_t kNoStart = ~0u;
constexpr unsigned kMaxGroupTerms = 4;

/// Node byte -> Opcode for the operation nodes, from the one table.
constexpr std::array<uint8_t, 256> buildByteToOpcode() {
  std::array<uint8_t, 256> t{};
  for (auto &x : t)
    x = kNoOpcode;
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL) t[BYTE] = Op##NAME;
#define RIGC_SELECT(NAME, BYTE, MNEMONIC, IR_OP) t[BYTE] = Op##NAME;
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP) t[BYTE] = Op##NAME;
#include "rigc/Opcodes.def"
  return t;
}
constexpr std::array<uint8_t, 256> kByteToOpcode = buildByteToOpcode();

// During translation an operand is a plug index, or a constant or temporary
// slot tagged in its top bits; the tags are resolved into frame indices once
// the number of distinct constants is known. Plugs are < 2^20 (format limit).
constexpr uint32_t kConstTag = 1u << 31;
constexpr uint32_t kTempTag = 1u << 30;
constexpr uint32_t kTagMask = kConstTag | kTempTag;

// The batch code's operands: a base selector in the top two bits (the block
// of channels, the program's pre-broadcast constants, the call's temporaries)
// and the index within that base; every base has W floats per index.
constexpr uint32_t kBatchConstants = 1u << 30;
constexpr uint32_t kBatchTemps = 2u << 30;
constexpr uint32_t kBatchIndexMask = (1u << 30) - 1;

// Temporaries hoisted out of their expression into a group get slots of their
// own, numbered from here, after the stack temporaries. They live until the
// end of their chunk of a level: the batch code's chunks hold at most
// kBatchHoistLimit of them (its temporaries are an array on the stack), the
// scalar code's a whole level (its temporaries are in the caller's frame).
constexpr uint32_t kHoistedBase = 1u << 20;
constexpr uint32_t kBatchHoistLimit = 128;

// Stack temporaries an expression can need at once. Operands are emitted left
// to right, so while a node's last operand is evaluated its first ones (at
// most 4: hermite has 5) hold temporaries, at every node of the path from the
// root, which the verifier bounds by format::kMaxDepth nodes. (The iterative
// VM's stack depth, which the verifier also bounds, is for right-to-left
// order and does not bound this one.)
constexpr uint32_t kMaxStackTemps = 4 * format::kMaxDepth;

struct Translator {
  std::vector<FastProgram::Instruction> code; ///< the current expression's
  std::vector<uint32_t> &terms;
  std::vector<float> &constants;
  std::unordered_map<uint32_t, uint32_t> constantSlot; // bit pattern -> slot
  ExpressionView view;
  uint32_t nextTemp = 0, maxTemps = 0;

  uint32_t constant(float value) {
    const uint32_t bits = std::bit_cast<uint32_t>(value);
    auto [it, inserted] = constantSlot.try_emplace(bits, static_cast<uint32_t>(constants.size()));
    if (inserted)
      constants.push_back(value);
    return kConstTag | it->second;
  }

  /// Emits the tree at `pc` (advancing past it) and returns its operand.
  /// Recursion is bounded by format::kMaxDepth: the code was verified. The
  /// root's result goes to the output channel, so its temporary is not counted.
  uint32_t tree(const uint8_t *&pc, bool isRoot = false) {
    const uint8_t b = *pc++;
    const format::NodeInfo &info = format::nodeInfo(b);
    switch (info.cls) {
    case format::NodeClass::Constant: return constant(view.constants[b & 15u]);
    case format::NodeClass::Input: return view.inputPlugs[b & 15u];
    case format::NodeClass::WideConstant: return constant(view.constants[(b & 15u) << 4 | (*pc++ & 15u)]);
    case format::NodeClass::WideInput: return view.inputPlugs[(b & 15u) << 4 | (*pc++ & 15u)];
    default: break;
    }
    FastProgram::Instruction insn{};
    insn.op = kByteToOpcode[b];
    for (unsigned i = 0; i < info.arity; ++i)
      insn.src[i] = tree(pc);
    // The operands' temporaries are the top of the temporary stack: pop them,
    // then push the result (which may reuse the first one's slot).
    for (unsigned i = 0; i < info.arity; ++i)
      if (insn.src[i] & kTempTag)
        --nextTemp;
    insn.dst = kTempTag | nextTemp++;
    if (!isRoot)
      maxTemps = std::max(maxTemps, nextTemp);
    append(insn);
    return insn.dst;
  }

  /// Appends, merging a madd into the affine chain that computes its addend.
  void append(const FastProgram::Instruction &insn) {
    if (insn.op == OpMAdd && !code.empty()) {
      FastProgram::Instruction &prev = code.back();
      const bool chainable = prev.op == OpMAdd || prev.op == OpMul || prev.op == OpAffine;
      if (chainable && (prev.dst & kTempTag) && insn.src[2] == prev.dst) {
        if (prev.op != OpAffine) {
          const uint32_t first = static_cast<uint32_t>(terms.size());
          terms.push_back(prev.src[0]);
          terms.push_back(prev.src[1]);
          prev.src[0] = prev.op == OpMAdd ? prev.src[2] : kNoStart;
          prev.src[1] = first;
          prev.src[2] = 1;
          prev.op = OpAffine;
        }
        terms.push_back(insn.src[0]);
        terms.push_back(insn.src[1]);
        prev.src[2] += 1;
        prev.dst = insn.dst;
        return;
      }
    }
    code.push_back(insn);
  }
};

/// Operands an instruction reads from src[] (the affine chain's terms are
/// resolved separately).
unsigned sourceCount(uint8_t op) {
  switch (op) {
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL) case Op##NAME: return ARITY;
#define RIGC_SELECT(NAME, BYTE, MNEMONIC, IR_OP) case Op##NAME: return 3;
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP) case Op##NAME: return 4;
#include "rigc/Opcodes.def"
  case OpMove: return 1;
  default: return 0;
  }
}

} // namespace

FastProgram::FastProgram(const Program &program) : plugCount_(program.plugCount()) {
  Translator t{{}, terms_, constants_, {}, {}};
  const uint32_t count = program.expressionCount();
  std::vector<std::vector<Instruction>> perExpression(count);
  std::vector<uint32_t> level(count, 0);
  std::unordered_map<uint32_t, uint32_t> producer; // output plug -> expression
  uint32_t maxLevel = 0;
  for (uint32_t e = 0; e < count; ++e) {
    t.view = program.expression(e);
    t.nextTemp = 0;
    t.code.clear();
    const uint8_t *pc = t.view.code.data();
    const uint32_t root = t.tree(pc, /*isRoot=*/true);
    if (!t.code.empty() && t.code.back().dst == root && (root & kTempTag)) {
      t.code.back().dst = t.view.outputPlug; // the root writes the channel itself
    } else {
      Instruction move{};
      move.op = OpMove;
      move.dst = t.view.outputPlug;
      move.src[0] = root;
      t.code.push_back(move);
    }
    perExpression[e] = t.code;
    initPlugs_.push_back(t.view.outputPlug);
    initValues_.push_back(t.view.init);
    // The file is in dependency order, so every producer is already known.
    for (uint32_t plug : t.view.inputPlugs)
      if (auto it = producer.find(plug); it != producer.end())
        level[e] = std::max(level[e], level[it->second] + 1);
    producer.emplace(t.view.outputPlug, e);
    maxLevel = std::max(maxLevel, level[e]);
  }

  // An instruction a group can take: an affine chain of at most
  // kMaxGroupTerms terms, a madd or a mul. Returns its terms (0: not one).
  auto groupTerms = [&](const Instruction &i) -> unsigned {
    if (i.op == OpAffine)
      return i.src[2] <= kMaxGroupTerms ? i.src[2] : 0;
    return i.op == OpMAdd || i.op == OpMul ? 1 : 0;
  };
  auto hasStart = [](const Instruction &i) {
    return i.op == OpMAdd || (i.op == OpAffine && i.src[0] != kNoStart);
  };
  auto termPairs = [&](const Instruction &i) { return i.op == OpAffine ? &terms_[i.src[1]] : i.src; };
  // The fastest form: every x a channel, every k and the start a constant,
  // so a record can hold the constants' values themselves.
  auto constantCoefficients = [&](const Instruction &i) {
    const uint32_t *pairs = termPairs(i);
    for (unsigned k = 0; k < groupTerms(i); ++k)
      if ((pairs[2 * k] & kTagMask) != 0 || (pairs[2 * k + 1] & kConstTag) == 0)
        return false;
    if (i.op == OpMAdd)
      return (i.src[2] & kConstTag) != 0;
    return i.op != OpAffine || i.src[0] == kNoStart || (i.src[0] & kConstTag) != 0;
  };
  auto readsTemporary = [&](const Instruction &i) {
    const uint32_t *pairs = termPairs(i);
    for (unsigned k = 0; k < 2 * groupTerms(i); ++k)
      if (pairs[k] & kTempTag)
        return true;
    const uint32_t start = i.op == OpMAdd ? i.src[2] : i.op == OpAffine ? i.src[0] : kNoStart;
    return start != kNoStart && (start & kTempTag);
  };
  auto isCompareSelect = [](uint8_t op) {
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP) if (op == Op##NAME) return true;
#include "rigc/Opcodes.def"
    return false;
  };

  // Emits the schedule: per level, the groups, then the groups of
  // compare-and-selects, then everything else in file order. With `hoist`
  // (both codes use it), an expression's own groupable instructions that
  // read only channels and constants (the arms of a select) move into the
  // level's groups, writing temporaries of their own; an expression left with
  // a single compare-and-select joins a group of those. The scalar code
  // hoists a whole level at once (its temporaries are in the caller's frame);
  // the batch code's temporaries live in a fixed array on the stack, so it
  // ends a chunk of the level (flush) before `hoistLimit` would be passed.
  struct Schedule {
    std::vector<Instruction> code;
    std::vector<uint32_t> groups;
    uint32_t hoisted = 0, groupedExpressions = 0;
  };
  auto schedule = [&](bool hoist, uint32_t hoistLimit) {
    Schedule out;
    struct Key {
      unsigned terms, start, constant;
    };
    auto keyOf = [&](const Instruction &i) {
      return Key{groupTerms(i), hasStart(i) ? 1u : 0u, constantCoefficients(i) ? 1u : 0u};
    };
    auto keyIndex = [](const Key &k) { return ((k.terms - 1) * 2 + k.start) * 2 + k.constant; };
    auto appendRecord = [&](const Instruction &i) {
      out.groups.push_back(i.dst);
      if (i.op == OpAffine) {
        if (i.src[0] != kNoStart)
          out.groups.push_back(i.src[0]);
        out.groups.insert(out.groups.end(), terms_.begin() + i.src[1],
                          terms_.begin() + i.src[1] + 2 * i.src[2]);
      } else {
        if (i.op == OpMAdd)
          out.groups.push_back(i.src[2]);
        out.groups.push_back(i.src[0]);
        out.groups.push_back(i.src[1]);
      }
    };
    auto emitGroup = [&](const Key &key, const std::vector<Instruction> &members) {
      if (members.empty())
        return;
      Instruction group{};
      group.op = OpGroup;
      group.src[0] = key.terms;
      group.src[1] = key.start;
      group.src[2] = static_cast<uint32_t>(out.groups.size());
      group.src[3] = static_cast<uint32_t>(members.size());
      group.src[4] = key.constant;
      for (const Instruction &m : members)
        appendRecord(m);
      out.code.push_back(group);
    };
    std::vector<Instruction> members[kMaxGroupTerms * 4];
    std::vector<Instruction> selects[kOpcodeCount];
    std::vector<Instruction> rest;
    uint32_t hoistedInChunk = 0;
    // Ends a chunk: its groups, its compare-and-select groups, the rest.
    auto flush = [&] {
      for (unsigned k = 0; k < kMaxGroupTerms * 4; ++k) {
        emitGroup(Key{k / 4 + 1, (k / 2) % 2, k % 2}, members[k]);
        members[k].clear();
      }
      for (unsigned op = 0; op < kOpcodeCount; ++op) {
        if (selects[op].empty())
          continue;
        Instruction group{};
        group.op = OpSelGroup;
        group.src[0] = op;
        group.src[2] = static_cast<uint32_t>(out.groups.size());
        group.src[3] = static_cast<uint32_t>(selects[op].size());
        for (const Instruction &sel : selects[op]) {
          out.groups.push_back(sel.dst);
          out.groups.insert(out.groups.end(), sel.src, sel.src + 4);
        }
        out.code.push_back(group);
        selects[op].clear();
      }
      for (const Instruction &insn : rest) {
        if (groupTerms(insn) > 0)
          emitGroup(keyOf(insn), {insn});
        else
          out.code.push_back(insn);
      }
      rest.clear();
      hoistedInChunk = 0;
    };
    for (uint32_t l = 0; l <= maxLevel && count > 0; ++l) {
      for (uint32_t e = 0; e < count; ++e) {
        if (level[e] != l)
          continue;
        std::vector<Instruction> code = perExpression[e];
        if (code.size() == 1 && groupTerms(code[0]) > 0) {
          members[keyIndex(keyOf(code[0]))].push_back(code[0]);
          ++out.groupedExpressions;
          continue;
        }
        if (hoist) {
          if (hoistedInChunk + code.size() > hoistLimit)
            flush();
          // Rename in program order: a stack slot may be reused once read.
          uint32_t renamed[kMaxStackTemps + 1];
          for (uint32_t slot = 0; slot <= kMaxStackTemps; ++slot)
            renamed[slot] = kTempTag | slot;
          auto rename = [&](uint32_t &x) {
            if (x != kNoStart && (x & kTempTag) && (x & ~kTagMask) <= kMaxStackTemps)
              x = renamed[x & ~kTagMask];
          };
          std::vector<Instruction> kept;
          for (Instruction insn : code) {
            if (insn.op == OpAffine) {
              rename(insn.src[0]);
              // Terms are shared with the other schedule: rename a copy.
              std::vector<uint32_t> pairs(terms_.begin() + insn.src[1],
                                          terms_.begin() + insn.src[1] + 2 * insn.src[2]);
              bool changed = false;
              for (uint32_t &x : pairs) {
                const uint32_t before = x;
                rename(x);
                changed |= x != before;
              }
              if (changed) {
                insn.src[1] = static_cast<uint32_t>(terms_.size());
                terms_.insert(terms_.end(), pairs.begin(), pairs.end());
              }
            } else {
              for (unsigned i = 0; i < sourceCount(insn.op); ++i)
                rename(insn.src[i]);
            }
            const bool writesTemp = (insn.dst & kTempTag) != 0;
            // (An expression with more hoistable arms than a chunk holds keeps
            // the rest in place: also found by fuzz_differential.)
            if (writesTemp && groupTerms(insn) > 0 && !readsTemporary(insn) &&
                hoistedInChunk < hoistLimit) {
              const uint32_t slot = insn.dst & ~kTagMask;
              insn.dst = kTempTag | (kHoistedBase + hoistedInChunk++);
              out.hoisted = std::max(out.hoisted, hoistedInChunk);
              renamed[slot] = insn.dst;
              members[keyIndex(keyOf(insn))].push_back(insn);
              continue;
            }
            if (writesTemp)
              renamed[insn.dst & ~kTagMask] = insn.dst;
            kept.push_back(insn);
          }
          if (kept.size() == 1 && isCompareSelect(kept[0].op)) {
            selects[kept[0].op].push_back(kept[0]);
            continue;
          }
          code = std::move(kept);
        }
        rest.insert(rest.end(), code.begin(), code.end());
      }
      flush(); // the next level may read this one's outputs
    }
    Instruction halt{};
    halt.op = OpHalt;
    out.code.push_back(halt);
    return out;
  };

  Schedule scalar = schedule(/*hoist=*/true, ~0u);
  Schedule batch = schedule(/*hoist=*/true, kBatchHoistLimit);
  groupedExpressions_ = scalar.groupedExpressions;

  // Resolve the tags: frame indices for the scalar code, and (for the batch
  // kernel) a base selector in the top bits: channels, constants, temporaries.
  const uint32_t constantBase = plugCount_;
  const uint32_t tempBase = constantBase + static_cast<uint32_t>(constants_.size());
  const uint32_t hoistedBase = tempBase + t.maxTemps;
  frameSize_ = hoistedBase + scalar.hoisted;
  auto frameIndex = [&](uint32_t &operand) {
    if (operand == kNoStart)
      return;
    const uint32_t index = operand & ~kTagMask;
    if (operand & kConstTag)
      operand = constantBase + index;
    else if (operand & kTempTag)
      operand = index >= kHoistedBase ? hoistedBase + (index - kHoistedBase) : tempBase + index;
  };
  auto batchOperand = [&](uint32_t &operand) {
    if (operand == kNoStart)
      return;
    const uint32_t index = operand & ~kTagMask;
    if (operand & kConstTag)
      operand = kBatchConstants | index;
    else if (operand & kTempTag)
      operand = kBatchTemps | (index >= kHoistedBase ? kMaxStackTemps + (index - kHoistedBase) : index);
  };
  // A constant-coefficient group's k and start slots hold the constant's bits.
  auto inlineConstant = [&](uint32_t &operand) {
    operand = std::bit_cast<uint32_t>(constants_[operand & ~kTagMask]);
  };
  auto resolve = [&](Schedule &sched, auto &&operand) {
    for (Instruction &insn : sched.code) {
      switch (insn.op) {
      case OpHalt: break;
      case OpGroup: {
        const unsigned n = insn.src[0], start = insn.src[1];
        const bool constant = insn.src[4] != 0;
        uint32_t *record = &sched.groups[insn.src[2]];
        for (uint32_t r = 0; r < insn.src[3]; ++r, record += 1 + start + 2 * n) {
          operand(record[0]);
          if (start)
            constant ? inlineConstant(record[1]) : operand(record[1]);
          for (unsigned k = 0; k < n; ++k) {
            operand(record[1 + start + 2 * k]);
            constant ? inlineConstant(record[2 + start + 2 * k]) : operand(record[2 + start + 2 * k]);
          }
        }
        break;
      }
      case OpSelGroup: {
        uint32_t *record = &sched.groups[insn.src[2]];
        for (uint32_t r = 0; r < 5 * insn.src[3]; ++r)
          operand(record[r]);
        break;
      }
      case OpAffine:
        operand(insn.dst);
        operand(insn.src[0]);
        break;
      default:
        operand(insn.dst);
        for (unsigned i = 0; i < sourceCount(insn.op); ++i)
          operand(insn.src[i]);
      }
    }
  };
  resolve(scalar, frameIndex);
  resolve(batch, batchOperand);
  // The chains' terms: the scalar code's copy by frame index, the batch's by base.
  batchTerms_ = terms_;
  for (uint32_t &x : terms_)
    frameIndex(x);
  for (uint32_t &x : batchTerms_)
    batchOperand(x);
  for (Instruction &insn : scalar.code)
    if (insn.op == OpGroup)
      insn.op = static_cast<uint8_t>(OpGroupFirst + (insn.src[0] - 1) * 4 + insn.src[1] * 2 + insn.src[4]);
  code_ = std::move(scalar.code);
  groups_ = std::move(scalar.groups);
  batchCode_ = std::move(batch.code);
  batchGroups_ = std::move(batch.groups);
  for (unsigned width : {4u, 8u}) {
    std::vector<float> &b = width == 4 ? broadcast4_ : broadcast8_;
    for (float c : constants_)
      b.insert(b.end(), width, c);
  }
}

uint32_t FastProgram::affineChainCount() const {
  return static_cast<uint32_t>(
      std::count_if(code_.begin(), code_.end(), [](const Instruction &i) { return i.op == OpAffine; }));
}

uint32_t FastProgram::groupCount() const {
  return static_cast<uint32_t>(
      std::count_if(code_.begin(), code_.end(), [](const Instruction &i) {
        return i.op >= OpGroupFirst && i.op <= OpGroupLast;
      }));
}

void FastProgram::initializeFrame(std::span<float> frame) const {
  std::copy(constants_.begin(), constants_.end(), frame.begin() + plugCount_);
  for (size_t i = 0; i < initPlugs_.size(); ++i)
    frame[initPlugs_[i]] = initValues_[i];
}

// ---------------------------------------------------------------------------
// Scalar evaluation.

namespace {

inline float affine(const FastProgram::Instruction &insn, const uint32_t *terms, const float *f) {
  const uint32_t *term = terms + insn.src[1];
  float acc = insn.src[0] == kNoStart ? sem::mul(f[term[0]], f[term[1]])
                                      : sem::madd(f[term[0]], f[term[1]], f[insn.src[0]]);
  for (uint32_t i = 1; i < insn.src[2]; ++i)
    acc = sem::madd(f[term[2 * i]], f[term[2 * i + 1]], acc);
  return acc;
}

/// One group: `count` records of (output, [start], x1, k1, ..., xN, kN).
template <unsigned N, bool Start>
inline void affineGroup(const uint32_t *record, uint32_t count, float *f) {
  constexpr unsigned kStride = 1 + (Start ? 1 : 0) + 2 * N;
  for (uint32_t r = 0; r < count; ++r, record += kStride) {
    const uint32_t *term = record + 1 + (Start ? 1 : 0);
    float acc = Start ? sem::madd(f[term[0]], f[term[1]], f[record[1]]) : sem::mul(f[term[0]], f[term[1]]);
    for (unsigned i = 1; i < N; ++i)
      acc = sem::madd(f[term[2 * i]], f[term[2 * i + 1]], acc);
    f[record[0]] = acc;
  }
}

/// The same with the constants' values in the records (a constant group).
template <unsigned N, bool Start>
inline void constantAffineGroup(const uint32_t *record, uint32_t count, float *f) {
  constexpr unsigned kStride = 1 + (Start ? 1 : 0) + 2 * N;
  for (uint32_t r = 0; r < count; ++r, record += kStride) {
    const uint32_t *term = record + 1 + (Start ? 1 : 0);
    float acc = Start ? sem::madd(f[term[0]], std::bit_cast<float>(term[1]), std::bit_cast<float>(record[1]))
                      : sem::mul(f[term[0]], std::bit_cast<float>(term[1]));
    for (unsigned i = 1; i < N; ++i)
      acc = sem::madd(f[term[2 * i]], std::bit_cast<float>(term[2 * i + 1]), acc);
    f[record[0]] = acc;
  }
}

/// A group of compare-and-selects of one comparison: records of (output,
/// lhs, rhs, then, else).
template <float (*Compare)(float, float)>
inline void selectGroupOf(const uint32_t *record, uint32_t count, float *f) {
  for (uint32_t r = 0; r < count; ++r, record += 5)
    f[record[0]] = sem::select(Compare(f[record[1]], f[record[2]]), f[record[3]], f[record[4]]);
}

void selectGroup(uint32_t op, const uint32_t *records, uint32_t count, float *f) {
  switch (op) {
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP)                                          \
  case Op##NAME: return selectGroupOf<CMP>(records, count, f);
#include "rigc/Opcodes.def"
  default: return; // never built
  }
}

} // namespace

#if defined(__GNUC__)
#define RIGC_COMPUTED_GOTO 1
#endif

void FastProgram::evaluate(std::span<float> frame) const {
  float *f = frame.data();
  const uint32_t *terms = terms_.data();
  const uint32_t *groups = groups_.data();
  const Instruction *ip = code_.data();
#if RIGC_COMPUTED_GOTO
  // One indirect jump per instruction, from the end of each handler, so each
  // handler's jump gets its own branch-predictor history.
  static const void *const labels[kOpcodeCount] = {
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL) &&do_##NAME,
#define RIGC_SELECT(NAME, BYTE, MNEMONIC, IR_OP) &&do_##NAME,
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP) &&do_##NAME,
#include "rigc/Opcodes.def"
      // OpGroup never reaches the scalar code: the constructor turns every
      // group into its specialized form (OpGroupFirst + index). Its slot is
      // Halt's, as in the switch form, whose default returns.
      &&do_Move, &&do_Affine, &&do_Halt,
      &&do_G1, &&do_G1C, &&do_G1S, &&do_G1SC, &&do_G2, &&do_G2C, &&do_G2S, &&do_G2SC,
      &&do_G3, &&do_G3C, &&do_G3S, &&do_G3SC, &&do_G4, &&do_G4C, &&do_G4S, &&do_G4SC,
      &&do_SelGroup, &&do_Halt};
#define RIGC_CASE(NAME) do_##NAME:
#define RIGC_NEXT() goto *labels[(++ip)->op]
  goto *labels[ip->op];
#else
#define RIGC_CASE(NAME) case Op##NAME:
#define RIGC_NEXT() ++ip; continue
  for (;;)
    switch (ip->op) {
#endif
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL)                                       \
  RIGC_CASE(NAME) {                                                                            \
    float a[ARITY];                                                                            \
    for (unsigned i = 0; i < ARITY; ++i)                                                       \
      a[i] = f[ip->src[i]];                                                                    \
    f[ip->dst] = EVAL;                                                                         \
    RIGC_NEXT();                                                                               \
  }
#define RIGC_SELECT(NAME, BYTE, MNEMONIC, IR_OP)                                                \
  RIGC_CASE(NAME) {                                                                            \
    f[ip->dst] = sem::select(f[ip->src[0]], f[ip->src[1]], f[ip->src[2]]);                     \
    RIGC_NEXT();                                                                               \
  }
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP)                                          \
  RIGC_CASE(NAME) {                                                                            \
    f[ip->dst] = sem::select(CMP(f[ip->src[0]], f[ip->src[1]]), f[ip->src[2]], f[ip->src[3]]); \
    RIGC_NEXT();                                                                               \
  }
#include "rigc/Opcodes.def"
    RIGC_CASE(Move) {
      f[ip->dst] = f[ip->src[0]];
      RIGC_NEXT();
    }
    RIGC_CASE(Affine) {
      f[ip->dst] = affine(*ip, terms, f);
      RIGC_NEXT();
    }
#define RIGC_GROUP_CASE(LABEL, N, START, CONSTANT)                                              \
    RIGC_CASE(LABEL) {                                                                         \
      if (CONSTANT)                                                                            \
        constantAffineGroup<N, START>(groups + ip->src[2], ip->src[3], f);                     \
      else                                                                                     \
        affineGroup<N, START>(groups + ip->src[2], ip->src[3], f);                             \
      RIGC_NEXT();                                                                             \
    }
    RIGC_GROUP_CASE(G1, 1, false, false) RIGC_GROUP_CASE(G1C, 1, false, true)
    RIGC_GROUP_CASE(G1S, 1, true, false) RIGC_GROUP_CASE(G1SC, 1, true, true)
    RIGC_GROUP_CASE(G2, 2, false, false) RIGC_GROUP_CASE(G2C, 2, false, true)
    RIGC_GROUP_CASE(G2S, 2, true, false) RIGC_GROUP_CASE(G2SC, 2, true, true)
    RIGC_GROUP_CASE(G3, 3, false, false) RIGC_GROUP_CASE(G3C, 3, false, true)
    RIGC_GROUP_CASE(G3S, 3, true, false) RIGC_GROUP_CASE(G3SC, 3, true, true)
    RIGC_GROUP_CASE(G4, 4, false, false) RIGC_GROUP_CASE(G4C, 4, false, true)
    RIGC_GROUP_CASE(G4S, 4, true, false) RIGC_GROUP_CASE(G4SC, 4, true, true)
#undef RIGC_GROUP_CASE
    RIGC_CASE(SelGroup) {
      selectGroup(ip->src[0], groups + ip->src[2], ip->src[3], f);
      RIGC_NEXT();
    }
    RIGC_CASE(Halt) { return; }
#if !RIGC_COMPUTED_GOTO
    default: return;
    }
#endif
#undef RIGC_CASE
#undef RIGC_NEXT
}

// ---------------------------------------------------------------------------
// Batch evaluation: the frame of W characters, lane-interleaved.

namespace {

#if defined(__GNUC__)
#define RIGC_HAVE_VECTORS 1

/// W lanes of float and of int32, as GCC/Clang vector extensions.
struct Lanes4 {
  static constexpr unsigned W = 4;
  typedef float F __attribute__((vector_size(16)));
  typedef int32_t I __attribute__((vector_size(16)));
};
struct Lanes8 {
  static constexpr unsigned W = 8;
  typedef float F __attribute__((vector_size(32)));
  typedef int32_t I __attribute__((vector_size(32)));
};

#define RIGC_INLINE inline __attribute__((always_inline))

/// The batch kernel. Always inlined into the per-width entry points below, so
/// the AVX2 one is compiled for AVX2 as a whole and no vector value ever
/// crosses a function boundary (which would change the ABI).
// These pass vectors by value, which GCC warns changes the ABI without AVX;
// they are always inlined, so no call (and no ABI) is ever involved.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
template <class L> RIGC_INLINE typename L::F loadLanes(const float *at) {
  typename L::F v;
  std::memcpy(&v, at, sizeof v);
  return v;
}
template <class L> RIGC_INLINE void storeLanes(float *at, typename L::F v) { std::memcpy(at, &v, sizeof v); }

/// A constant-coefficient group on W lanes: records of (output, [start
/// value], x channel, k value, ...), values as float bits. The output is a
/// channel or (a select's arm) a temporary, so it goes through its base.
template <class L, unsigned N, bool Start>
RIGC_INLINE void constantGroup(const uint32_t *record, uint32_t count, float *const *base) {
  float *block = base[0];
  using F = typename L::F;
  constexpr unsigned W = L::W;
  constexpr unsigned kStride = 1 + (Start ? 1 : 0) + 2 * N;
  for (uint32_t r = 0; r < count; ++r, record += kStride) {
    const uint32_t *term = record + 1 + (Start ? 1 : 0);
    F acc = loadLanes<L>(block + size_t(term[0]) * W) * std::bit_cast<float>(term[1]);
    if (Start)
      acc = acc + std::bit_cast<float>(record[1]);
    for (unsigned i = 1; i < N; ++i) {
      F p = loadLanes<L>(block + size_t(term[2 * i]) * W) * std::bit_cast<float>(term[2 * i + 1]);
      acc = p + acc;
    }
    storeLanes<L>(base[record[0] >> 30] + size_t(record[0] & kBatchIndexMask) * W, acc);
  }
}

template <class L>
RIGC_INLINE void runConstantGroup(const uint32_t *s, const uint32_t *groups, float *const *block) {
  const uint32_t *records = groups + s[2];
  switch (s[0] * 2 + s[1]) {
  case 2: return constantGroup<L, 1, false>(records, s[3], block);
  case 3: return constantGroup<L, 1, true>(records, s[3], block);
  case 4: return constantGroup<L, 2, false>(records, s[3], block);
  case 5: return constantGroup<L, 2, true>(records, s[3], block);
  case 6: return constantGroup<L, 3, false>(records, s[3], block);
  case 7: return constantGroup<L, 3, true>(records, s[3], block);
  case 8: return constantGroup<L, 4, false>(records, s[3], block);
  case 9: return constantGroup<L, 4, true>(records, s[3], block);
  default: return; // never built
  }
}

/// What one batch call works on: the bases its operands select.
struct BatchBases {
  float *base[3]; ///< channels block, pre-broadcast constants, temporaries
};

template <class L> RIGC_INLINE void runBlock(const FastProgram::Instruction *ip, const uint32_t *terms,
                                             const uint32_t *groups, const BatchBases &bb) {
  using F = typename L::F;
  using I = typename L::I;
  constexpr unsigned W = L::W;
  float *const *base = bb.base;
  // Macros rather than lambdas: a helper function taking or returning a
  // vector would change the ABI between the AVX2 and the baseline code.
  // A comparison gives an all-ones lane for true; BOOL turns masks into the
  // 1.0f/0.0f of rigc::sem, PICK chooses between two values like sem::select.
#define AT(i) (base[(i) >> 30] + size_t((i) & kBatchIndexMask) * W)
#define LOAD(i) loadLanes<L>(AT(i))
#define STORE(i, v) storeLanes<L>(AT(i), (v))
#define BITS(v) reinterpret_cast<I>(v)
#define FLOATS(v) reinterpret_cast<F>(v)
#define BOOL(mask) FLOATS((mask) & BITS(one))
#define PICK(mask, a, b) FLOATS(((mask) & BITS(a)) | (~(mask) & BITS(b)))
#define TRUTHY(c) reinterpret_cast<I>((c) != zero)
  const F one = F{} + 1.0f;
  const F zero = F{};
  const I signBit = I{} + int32_t(0x80000000u);

  for (;; ++ip) {
    const uint32_t *s = ip->src;
    switch (ip->op) {
    case OpAdd: STORE(ip->dst, LOAD(s[0]) + LOAD(s[1])); continue;
    case OpSub: STORE(ip->dst, LOAD(s[0]) - LOAD(s[1])); continue;
    case OpMul: STORE(ip->dst, LOAD(s[0]) * LOAD(s[1])); continue;
    case OpDiv: STORE(ip->dst, LOAD(s[0]) / LOAD(s[1])); continue;
    case OpMAdd: { F p = LOAD(s[0]) * LOAD(s[1]); STORE(ip->dst, p + LOAD(s[2])); continue; }
    case OpMSub: { F p = LOAD(s[0]) * LOAD(s[1]); STORE(ip->dst, p - LOAD(s[2])); continue; }
    case OpNMSub: { F p = LOAD(s[0]) * LOAD(s[1]); STORE(ip->dst, LOAD(s[2]) - p); continue; }
    case OpNeg: STORE(ip->dst, FLOATS(BITS(LOAD(s[0])) ^ signBit)); continue;
    case OpAbs: STORE(ip->dst, FLOATS(BITS(LOAD(s[0])) & ~signBit)); continue;
    case OpMin: { F a = LOAD(s[0]), b = LOAD(s[1]); STORE(ip->dst, PICK(BITS(a < b), a, b)); continue; }
    case OpMax: { F a = LOAD(s[0]), b = LOAD(s[1]); STORE(ip->dst, PICK(BITS(a > b), a, b)); continue; }
    case OpClamp: {
      F lo = LOAD(s[0]), hi = LOAD(s[1]), v = LOAD(s[2]);
      F upper = PICK(BITS(v > hi), hi, v);
      STORE(ip->dst, PICK(BITS(v < lo), lo, upper));
      continue;
    }
    case OpAnd: STORE(ip->dst, BOOL(TRUTHY(LOAD(s[0])) & TRUTHY(LOAD(s[1])))); continue;
    case OpOr: STORE(ip->dst, BOOL(TRUTHY(LOAD(s[0])) | TRUTHY(LOAD(s[1])))); continue;
    case OpNot: STORE(ip->dst, BOOL(~TRUTHY(LOAD(s[0])))); continue;
    case OpCmpEq: STORE(ip->dst, BOOL(BITS(LOAD(s[0]) == LOAD(s[1])))); continue;
    case OpCmpNe: STORE(ip->dst, BOOL(BITS(LOAD(s[0]) != LOAD(s[1])))); continue;
    case OpCmpGt: STORE(ip->dst, BOOL(BITS(LOAD(s[0]) > LOAD(s[1])))); continue;
    case OpCmpGe: STORE(ip->dst, BOOL(BITS(LOAD(s[0]) >= LOAD(s[1])))); continue;
    case OpCmpLt: STORE(ip->dst, BOOL(BITS(LOAD(s[0]) < LOAD(s[1])))); continue;
    case OpCmpLe: STORE(ip->dst, BOOL(BITS(LOAD(s[0]) <= LOAD(s[1])))); continue;
    case OpSelect: STORE(ip->dst, PICK(TRUTHY(LOAD(s[0])), LOAD(s[1]), LOAD(s[2]))); continue;
    case OpSelEq: STORE(ip->dst, PICK(BITS(LOAD(s[0]) == LOAD(s[1])), LOAD(s[2]), LOAD(s[3]))); continue;
    case OpSelNe: STORE(ip->dst, PICK(BITS(LOAD(s[0]) != LOAD(s[1])), LOAD(s[2]), LOAD(s[3]))); continue;
    case OpSelGt: STORE(ip->dst, PICK(BITS(LOAD(s[0]) > LOAD(s[1])), LOAD(s[2]), LOAD(s[3]))); continue;
    case OpSelGe: STORE(ip->dst, PICK(BITS(LOAD(s[0]) >= LOAD(s[1])), LOAD(s[2]), LOAD(s[3]))); continue;
    case OpSelLt: STORE(ip->dst, PICK(BITS(LOAD(s[0]) < LOAD(s[1])), LOAD(s[2]), LOAD(s[3]))); continue;
    case OpSelLe: STORE(ip->dst, PICK(BITS(LOAD(s[0]) <= LOAD(s[1])), LOAD(s[2]), LOAD(s[3]))); continue;
    case OpMove: STORE(ip->dst, LOAD(s[0])); continue;
    case OpAffine: {
      const uint32_t *term = terms + s[1];
      F acc = LOAD(term[0]) * LOAD(term[1]);
      if (s[0] != kNoStart)
        acc = acc + LOAD(s[0]);
      for (uint32_t i = 1; i < s[2]; ++i) {
        F p = LOAD(term[2 * i]) * LOAD(term[2 * i + 1]);
        acc = p + acc;
      }
      STORE(ip->dst, acc);
      continue;
    }
    case OpGroup: {
      if (s[4] != 0) {
        runConstantGroup<L>(s, groups, base);
        continue;
      }
      // As affineGroup, W lanes at a time; N and the start are per group.
      const unsigned n = s[0];
      const bool start = s[1] != 0;
      const unsigned stride = 1 + (start ? 1 : 0) + 2 * n;
      const uint32_t *record = groups + s[2];
      for (uint32_t r = 0; r < s[3]; ++r, record += stride) {
        const uint32_t *term = record + 1 + (start ? 1 : 0);
        F acc = LOAD(term[0]) * LOAD(term[1]);
        if (start)
          acc = acc + LOAD(record[1]);
        for (unsigned i = 1; i < n; ++i) {
          F p = LOAD(term[2 * i]) * LOAD(term[2 * i + 1]);
          acc = p + acc;
        }
        STORE(record[0], acc);
      }
      continue;
    }
    case OpSelGroup: {
      const uint32_t *record = groups + s[2];
      switch (s[0]) {
#define RIGC_SELECT_GROUP(OPCODE, CMP)                                                          \
      case OPCODE:                                                                             \
        for (uint32_t r = 0; r < s[3]; ++r, record += 5) {                                     \
          F a = LOAD(record[1]), b = LOAD(record[2]);                                          \
          STORE(record[0], PICK(BITS(a CMP b), LOAD(record[3]), LOAD(record[4])));             \
        }                                                                                      \
        break;
        RIGC_SELECT_GROUP(OpSelEq, ==)
        RIGC_SELECT_GROUP(OpSelNe, !=)
        RIGC_SELECT_GROUP(OpSelGt, >)
        RIGC_SELECT_GROUP(OpSelGe, >=)
        RIGC_SELECT_GROUP(OpSelLt, <)
        RIGC_SELECT_GROUP(OpSelLe, <=)
#undef RIGC_SELECT_GROUP
      default: break; // never built
      }
      continue;
    }
    case OpHalt: return;
    default: break;
    }
    // Everything else: lane by lane through the scalar semantics. (The cases
    // above already continued, so their labels here are never reached.)
    switch (ip->op) {
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL)                                       \
    case Op##NAME: {                                                                           \
      const float *in[ARITY];                                                                  \
      for (unsigned i = 0; i < ARITY; ++i)                                                     \
        in[i] = AT(s[i]);                                                                      \
      float *out = AT(ip->dst);                                                                \
      for (unsigned lane = 0; lane < W; ++lane) {                                              \
        float a[ARITY];                                                                        \
        for (unsigned i = 0; i < ARITY; ++i)                                                   \
          a[i] = in[i][lane];                                                                  \
        out[lane] = EVAL;                                                                      \
      }                                                                                        \
      break;                                                                                   \
    }
#include "rigc/Opcodes.def"
    default: break;
    }
  }
#undef AT
#undef LOAD
#undef STORE
#undef BITS
#undef FLOATS
#undef BOOL
#undef PICK
#undef TRUTHY
}
#pragma GCC diagnostic pop

// The entry points own the temporaries: at most kMaxStackTemps per lane for
// an expression's own, then the hoisted ones, at most kBatchHoistLimit per
// chunk (12 kB in all for 8 lanes).
#if defined(__x86_64__) || defined(__i386__)
__attribute__((target("avx2"))) void runBlock8(const FastProgram::Instruction *ip, const uint32_t *terms,
                                               const uint32_t *groups, float *block, float *constants) {
  alignas(32) float temps[(kMaxStackTemps + kBatchHoistLimit) * 8];
  runBlock<Lanes8>(ip, terms, groups, BatchBases{{block, constants, temps}});
}
bool haveAvx2() {
  static const bool have = __builtin_cpu_supports("avx2");
  return have;
}
#else
void runBlock8(const FastProgram::Instruction *ip, const uint32_t *terms, const uint32_t *groups,
               float *block, float *constants) {
  alignas(32) float temps[(kMaxStackTemps + kBatchHoistLimit) * 8];
  runBlock<Lanes8>(ip, terms, groups, BatchBases{{block, constants, temps}});
}
bool haveAvx2() { return false; }
#endif
void runBlock4(const FastProgram::Instruction *ip, const uint32_t *terms, const uint32_t *groups,
               float *block, float *constants) {
  alignas(16) float temps[(kMaxStackTemps + kBatchHoistLimit) * 4];
  runBlock<Lanes4>(ip, terms, groups, BatchBases{{block, constants, temps}});
}
#else
#define RIGC_HAVE_VECTORS 0
#endif

} // namespace

unsigned FastProgram::batchWidth() {
#if RIGC_HAVE_VECTORS
  return haveAvx2() ? 8 : 4;
#else
  return 0;
#endif
}

bool FastProgram::supportsBatchWidth(unsigned width) {
#if RIGC_HAVE_VECTORS
  return width == 4 || (width == 8 && haveAvx2());
#else
  return false;
#endif
}

void FastProgram::initializeBlock(std::span<float> block, unsigned width) const {
  for (size_t i = 0; i < initPlugs_.size(); ++i)
    std::fill_n(block.begin() + size_t(initPlugs_[i]) * width, width, initValues_[i]);
}

void FastProgram::evaluateBlock(std::span<float> block, unsigned width) const {
#if RIGC_HAVE_VECTORS
  // The constants are only read; the const_cast lets one base table serve
  // loads and stores alike.
  if (width == 8)
    runBlock8(batchCode_.data(), batchTerms_.data(), batchGroups_.data(), block.data(),
              const_cast<float *>(broadcast8_.data()));
  else if (width == 4)
    runBlock4(batchCode_.data(), batchTerms_.data(), batchGroups_.data(), block.data(),
              const_cast<float *>(broadcast4_.data()));
#else
  (void)block;
  (void)width;
#endif
}

void FastProgram::packLane(std::span<const float> channels, std::span<float> block, unsigned width,
                           unsigned lane) const {
  for (uint32_t p = 0; p < plugCount_; ++p)
    block[size_t(p) * width + lane] = channels[p];
}

void FastProgram::unpackLane(std::span<const float> block, unsigned width, unsigned lane,
                             std::span<float> channels) const {
  for (uint32_t p = 0; p < plugCount_; ++p)
    channels[p] = block[size_t(p) * width + lane];
}

} // namespace rigc
