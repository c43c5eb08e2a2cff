//===- FastProgram.cpp - translating a Program into linear register code -----===//
//
// The constructor runs the steps of FastCode.h in order: translation
// (FastTranslate.cpp), dependency levels and the two schedules
// (FastSchedule.cpp), then resolves the tagged operands into the kernels'
// forms: frame indices for the scalar loop (FastScalar.cpp), base selectors
// for the batch kernel (FastBatch.cpp).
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
//===----------------------------------------------------------------------===//
#include "FastCode.h"

#include <algorithm>
#include <bit>

namespace rigc {

using namespace fast;

namespace {

/// Where the scalar code's frame puts each kind of operand.
struct FrameLayout {
  uint32_t constantBase, tempBase, hoistedBase;

  void resolve(uint32_t &operand) const {
    if (operand == kNoStart)
      return;
    const uint32_t index = operand & ~kTagMask;
    if (operand & kConstTag)
      operand = constantBase + index;
    else if (operand & kTempTag)
      operand = index >= kHoistedBase ? hoistedBase + (index - kHoistedBase) : tempBase + index;
  }
};

/// The batch kernel's operand: a base selector in the top bits (channels,
/// constants, temporaries; the hoisted ones after the stack ones).
void resolveBatch(uint32_t &operand) {
  if (operand == kNoStart)
    return;
  const uint32_t index = operand & ~kTagMask;
  if (operand & kConstTag)
    operand = kBatchConstants | index;
  else if (operand & kTempTag)
    operand = kBatchTemps | (index >= kHoistedBase ? kMaxStackTemps + (index - kHoistedBase) : index);
}

/// A group's records. A constant-coefficient group's k and start slots hold
/// the constant's bits.
template <class Operand>
void resolveGroup(const FastProgram::AffineGroup &g, std::vector<uint32_t> &groups,
                  const std::vector<float> &constants, const Operand &operand) {
  auto coefficient = [&](uint32_t &x) {
    if (g.constant)
      x = std::bit_cast<uint32_t>(constants[x & ~kTagMask]);
    else
      operand(x);
  };
  const unsigned n = g.terms, start = g.hasStart;
  uint32_t *record = &groups[g.firstRecord];
  for (uint32_t r = 0; r < g.records; ++r, record += 1 + start + 2 * n) {
    operand(record[0]);
    if (start)
      coefficient(record[1]);
    for (unsigned k = 0; k < n; ++k) {
      operand(record[1 + start + 2 * k]);
      coefficient(record[2 + start + 2 * k]);
    }
  }
}

/// A SelArms group's records: the arms' starts and k slots hold the
/// constants' bits, an arm without a start -0.0's (x*k + -0 is x*k, bit for
/// bit, in the default rounding).
template <class Operand>
void resolveArms(const FastProgram::ArmsGroup &g, std::vector<uint32_t> &groups,
                 const std::vector<float> &constants, const Operand &operand) {
  auto constant = [&](uint32_t &x) {
    x = std::bit_cast<uint32_t>(x == kNoStart ? -0.0f : constants[x & ~kTagMask]);
  };
  const unsigned arm = 1 + 2 * g.terms;
  uint32_t *record = &groups[g.firstRecord];
  for (uint32_t r = 0; r < g.records; ++r, record += 3 + 2 * arm) {
    for (unsigned i = 0; i < 3; ++i)
      operand(record[i]);
    for (uint32_t *a : {record + 3, record + 3 + arm}) {
      constant(a[0]);
      for (unsigned k = 0; k < g.terms; ++k) {
        operand(a[1 + 2 * k]);
        constant(a[2 + 2 * k]);
      }
    }
  }
}

/// Every operand of a schedule (the chains' terms are resolved separately).
template <class Operand>
void resolveSchedule(Schedule &sched, const std::vector<float> &constants, const Operand &operand) {
  for (Instruction &insn : sched.code) {
    switch (insn.op) {
    case OpHalt: break;
    case OpGroup: resolveGroup(insn.group, sched.groups, constants, operand); break;
    case OpSelArms: resolveArms(insn.arms, sched.groups, constants, operand); break;
    case OpSelGroup: {
      uint32_t *record = &sched.groups[insn.selects.firstRecord];
      for (uint32_t r = 0; r < 5 * insn.selects.records; ++r)
        operand(record[r]);
      break;
    }
    case OpAffine:
      operand(insn.dst);
      operand(insn.chain.start);
      break;
    default:
      operand(insn.dst);
      for (unsigned i = 0; i < sourceCount(insn.op); ++i)
        operand(insn.src[i]);
    }
  }
}

/// The scalar code's group opcodes name their form (OpGroupFirst + (terms -
/// 1) * 2 + constant: every scalar group has a start; OpSelArmsFirst +
/// (terms - 1) * 4 + comparison).
void specializeGroups(std::vector<Instruction> &code) {
  for (Instruction &insn : code)
    if (insn.op == OpGroup)
      insn.op = static_cast<uint8_t>(OpGroupFirst + (insn.group.terms - 1) * 2 + insn.group.constant);
    else if (insn.op == OpSelArms)
      insn.op = static_cast<uint8_t>(OpSelArmsFirst + (insn.arms.terms - 1) * 4 +
                                     selectArmsComparison(insn.arms.compare));
}

} // namespace

FastProgram::FastProgram(const Program &program) : plugCount_(program.plugCount()) {
  Translation t = translate(program);
  for (uint32_t e = 0; e < program.expressionCount(); ++e) {
    const ExpressionView view = program.expression(e);
    initPlugs_.push_back(view.outputPlug);
    initValues_.push_back(view.init);
  }
  const std::vector<uint32_t> level = dependencyLevels(program);
  Schedule scalar = schedule(t, level, ~0u, /*selectArms=*/true, /*startEveryGroup=*/true);
  Schedule batch = schedule(t, level, kBatchHoistLimit, /*selectArms=*/false, /*startEveryGroup=*/false);
  groupedExpressions_ = scalar.groupedExpressions;
  constants_ = std::move(t.constants);
  tables_ = std::move(t.tables);

  const uint32_t constantBase = plugCount_;
  const uint32_t tempBase = constantBase + static_cast<uint32_t>(constants_.size());
  const FrameLayout frame{constantBase, tempBase, tempBase + t.maxTemps};
  frameSize_ = frame.hoistedBase + scalar.hoisted;
  resolveSchedule(scalar, constants_, [&](uint32_t &x) { frame.resolve(x); });
  resolveSchedule(batch, constants_, [](uint32_t &x) { resolveBatch(x); });
  // The chains' terms: the scalar code's copy by frame index, the batch's by base.
  terms_ = std::move(t.terms);
  batchTerms_ = terms_;
  for (uint32_t &x : terms_)
    frame.resolve(x);
  for (uint32_t &x : batchTerms_)
    resolveBatch(x);
  specializeGroups(scalar.code);
  code_ = std::move(scalar.code);
  groups_ = std::move(scalar.groups);
  batchCode_ = std::move(batch.code);
  batchGroups_ = std::move(batch.groups);
  for (float c : constants_) {
    broadcast4_.insert(broadcast4_.end(), 4, c);
    broadcast8_.insert(broadcast8_.end(), 8, c);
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

} // namespace rigc
