//===- FastScalar.cpp - the FastProgram's scalar loop --------------------------===//
//
// One character on one frame (rigc/FastProgram.h): every instruction computes
// its operation with rigc/OpSemantics.h, so the results are the plain VMs'
// bit for bit. Dispatch is by computed goto where the compiler has it (GCC,
// Clang) and a switch otherwise; each group kind has its own unrolled loop.
//
//===----------------------------------------------------------------------===//
#include "FastCode.h"

#include "rigc/Format.h"
#include "rigc/Operations.h"

#include <algorithm>
#include <bit>

namespace rigc {

using namespace fast;

void FastProgram::initializeFrame(std::span<float> frame) const {
  std::copy(constants_.begin(), constants_.end(), frame.begin() + plugCount_);
  for (size_t i = 0; i < initPlugs_.size(); ++i)
    frame[initPlugs_[i]] = initValues_[i];
}

#if defined(__GNUC__)
#define RIGC_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define RIGC_ALWAYS_INLINE inline
#endif

namespace {

inline float affine(const FastProgram::Chain &chain, const uint32_t *terms, const float *f) {
  const uint32_t *term = terms + chain.firstTerm;
  float acc = chain.start == kNoStart ? sem::mul(f[term[0]], f[term[1]])
                                      : sem::madd(f[term[0]], f[term[1]], f[chain.start]);
  for (uint32_t i = 1; i < chain.termCount; ++i)
    acc = sem::madd(f[term[2 * i]], f[term[2 * i + 1]], acc);
  return acc;
}

/// The value of (start, x1, k1, ..., xN, kN): ((start + x1*k1) + x2*k2)...,
/// each step a madd; with `Constant` every k and the start are the constants'
/// float bits, else frame slots.
template <unsigned N, bool Constant>
RIGC_ALWAYS_INLINE float affineTerms(const uint32_t *start, const float *f) {
  auto coefficient = [f](uint32_t k) { return Constant ? std::bit_cast<float>(k) : f[k]; };
  const uint32_t *term = start + 1;
  float acc = sem::madd(f[term[0]], coefficient(term[1]), coefficient(start[0]));
  for (unsigned i = 1; i < N; ++i)
    acc = sem::madd(f[term[2 * i]], coefficient(term[2 * i + 1]), acc);
  return acc;
}

/// One record of a group: (output, start, x1, k1, ..., xN, kN).
template <unsigned N, bool Constant>
RIGC_ALWAYS_INLINE void affineRecord(const uint32_t *record, float *f) {
  f[record[0]] = affineTerms<N, Constant>(record + 1, f);
}

/// `count` records of `Stride` words each, four per iteration (the loop's
/// own instructions were a fifth of an affine record's), then the two and
/// the one left.
template <unsigned Stride, void (*Record)(const uint32_t *, float *)>
RIGC_ALWAYS_INLINE void unrolled(const uint32_t *record, uint32_t count, float *f) {
  for (uint32_t quads = count >> 2; quads > 0; --quads, record += 4 * Stride) {
    Record(record, f);
    Record(record + Stride, f);
    Record(record + 2 * Stride, f);
    Record(record + 3 * Stride, f);
  }
  if (count & 2u) {
    Record(record, f);
    Record(record + Stride, f);
    record += 2 * Stride;
  }
  if (count & 1u)
    Record(record, f);
}

template <unsigned N, bool Constant>
RIGC_ALWAYS_INLINE void affineGroup(const uint32_t *record, uint32_t count, float *f) {
  unrolled<2 + 2 * N, affineRecord<N, Constant>>(record, count, f);
}

/// A group of compare-and-selects of one comparison: records of (output,
/// lhs, rhs, then, else).
template <float (*Compare)(float, float)>
inline void selectGroupOf(const uint32_t *record, uint32_t count, float *f) {
  for (uint32_t r = 0; r < count; ++r, record += 5)
    f[record[0]] = sem::select(Compare(f[record[1]], f[record[2]]), f[record[3]], f[record[4]]);
}

void selectGroup(const FastProgram::SelectGroup &g, const uint32_t *groups, float *f) {
  switch (g.compare) {
#define RIGC_COMPARISON(ENUM, MNEMONIC, SHORT, OPERATOR, BYTE, SEM, FLAGS)                      \
  case OpSel##SHORT: return selectGroupOf<sem::SEM>(groups + g.firstRecord, g.records, f);
#include "rigc/Operations.def"
  default: return; // never built
  }
}

/// One record of a SelArms group of one comparison: (output, lhs, rhs, then
/// arm, else arm), an arm (start, x1, k1, ..., xN, kN) of constants' bits.
/// The arm is picked by an offset, not a branch, and only its terms run: the
/// select's value, as the VMs' lazy select computes it.
template <unsigned N, float (*Compare)(float, float)>
RIGC_ALWAYS_INLINE void armsRecord(const uint32_t *record, float *f) {
  constexpr unsigned kArm = 1 + 2 * N;
  const bool taken = sem::truthy(Compare(f[record[1]], f[record[2]]));
  f[record[0]] = affineTerms<N, true>(record + 3 + (taken ? 0 : kArm), f);
}

template <unsigned N, float (*Compare)(float, float)>
RIGC_ALWAYS_INLINE void armsGroup(const uint32_t *record, uint32_t count, float *f) {
  unrolled<3 + 2 * (1 + 2 * N), armsRecord<N, Compare>>(record, count, f);
}

} // namespace

#if defined(__GNUC__)
#define RIGC_COMPUTED_GOTO 1
#endif

void FastProgram::evaluate(std::span<float> frame) const {
  float *f = frame.data();
  const uint32_t *terms = terms_.data();
  const uint32_t *groups = groups_.data();
  const float *tables = tables_.data();
  const Instruction *ip = code_.data();
#if RIGC_COMPUTED_GOTO
  // One indirect jump per instruction, from the end of each handler, so each
  // handler's jump gets its own branch-predictor history.
  static const void *const labels[kOpcodeCount] = {
#define RIGC_OPERATION(ENUM, MNEMONIC, ARITY, KIND, RESULT, BYTE, SEM, FLAGS, MAYA) &&do_##ENUM,
#define RIGC_COMPARISON(ENUM, MNEMONIC, SHORT, OPERATOR, BYTE, SEM, FLAGS) &&do_##ENUM, &&do_Sel##SHORT,
#define RIGC_TABLE(ENUM, MNEMONIC, BYTE, SEM, FLAGS) &&do_##ENUM,
#include "rigc/Operations.def"
      // OpGroup never reaches the scalar code: the constructor turns every
      // group into its specialized form (OpGroupFirst + index). Its slot is
      // Halt's, as in the switch form, whose default returns.
      &&do_Move, &&do_Affine, &&do_Halt,
      &&do_G1, &&do_G1C, &&do_G2, &&do_G2C, &&do_G3, &&do_G3C, &&do_G4, &&do_G4C,
      // OpSelArms, like OpGroup, is always specialized (OpSelArmsFirst + terms - 1).
      &&do_SelGroup, &&do_Halt,
      &&do_SA1Eq, &&do_SA1Ne, &&do_SA1Gt, &&do_SA1Ge, &&do_SA2Eq, &&do_SA2Ne, &&do_SA2Gt, &&do_SA2Ge,
      &&do_SA3Eq, &&do_SA3Ne, &&do_SA3Gt, &&do_SA3Ge, &&do_SA4Eq, &&do_SA4Ne, &&do_SA4Gt, &&do_SA4Ge,
      &&do_Halt};
#define RIGC_CASE(NAME) do_##NAME:
#define RIGC_NEXT() goto *labels[(++ip)->op]
  goto *labels[ip->op];
#else
#define RIGC_CASE(NAME) case Op##NAME:
#define RIGC_NEXT() ++ip; continue
  for (;;)
    switch (ip->op) {
#endif
#define RIGC_OPERATION(ENUM, MNEMONIC, ARITY, KIND, RESULT, BYTE, SEM, FLAGS, MAYA)             \
  RIGC_CASE(ENUM) {                                                                            \
    float a[ARITY];                                                                            \
    for (unsigned i = 0; i < ARITY; ++i)                                                       \
      a[i] = f[ip->src[i]];                                                                    \
    f[ip->dst] = ops::apply(&sem::SEM, a);                                                     \
    RIGC_NEXT();                                                                               \
  }
#define RIGC_SELECTION(ENUM, MNEMONIC, BYTE, SEM, FLAGS)                                        \
  RIGC_CASE(ENUM) {                                                                            \
    f[ip->dst] = sem::select(f[ip->src[0]], f[ip->src[1]], f[ip->src[2]]);                     \
    RIGC_NEXT();                                                                               \
  }
#define RIGC_COMPARISON(ENUM, MNEMONIC, SHORT, OPERATOR, BYTE, SEM, FLAGS)                      \
  RIGC_CASE(ENUM) {                                                                            \
    f[ip->dst] = sem::SEM(f[ip->src[0]], f[ip->src[1]]);                                       \
    RIGC_NEXT();                                                                               \
  }                                                                                            \
  RIGC_CASE(Sel##SHORT) {                                                                      \
    f[ip->dst] = sem::select(sem::SEM(f[ip->src[0]], f[ip->src[1]]), f[ip->src[2]], f[ip->src[3]]); \
    RIGC_NEXT();                                                                               \
  }
#define RIGC_TABLE(ENUM, MNEMONIC, BYTE, SEM, FLAGS)                                            \
  RIGC_CASE(ENUM) {                                                                            \
    f[ip->dst] = sem::SEM(tables + ip->src[1], f[ip->src[0]]);                                 \
    RIGC_NEXT();                                                                               \
  }
#include "rigc/Operations.def"
    RIGC_CASE(Move) {
      f[ip->dst] = f[ip->src[0]];
      RIGC_NEXT();
    }
    RIGC_CASE(Affine) {
      f[ip->dst] = affine(ip->chain, terms, f);
      RIGC_NEXT();
    }
#define RIGC_GROUP_CASE(LABEL, N, CONSTANT)                                                     \
    RIGC_CASE(LABEL) {                                                                         \
      affineGroup<N, CONSTANT>(groups + ip->group.firstRecord, ip->group.records, f);          \
      RIGC_NEXT();                                                                             \
    }
    RIGC_GROUP_CASE(G1, 1, false) RIGC_GROUP_CASE(G1C, 1, true)
    RIGC_GROUP_CASE(G2, 2, false) RIGC_GROUP_CASE(G2C, 2, true)
    RIGC_GROUP_CASE(G3, 3, false) RIGC_GROUP_CASE(G3C, 3, true)
    RIGC_GROUP_CASE(G4, 4, false) RIGC_GROUP_CASE(G4C, 4, true)
#undef RIGC_GROUP_CASE
    RIGC_CASE(SelGroup) {
      selectGroup(ip->selects, groups, f);
      RIGC_NEXT();
    }
#define RIGC_ARMS_CASE(N, SHORT, SEM)                                                           \
    RIGC_CASE(SA##N##SHORT) {                                                                  \
      armsGroup<N, sem::SEM>(groups + ip->arms.firstRecord, ip->arms.records, f);              \
      RIGC_NEXT();                                                                             \
    }
#define RIGC_ARMS_CASES(N)                                                                      \
    RIGC_ARMS_CASE(N, Eq, cmpeq) RIGC_ARMS_CASE(N, Ne, cmpne)                                  \
    RIGC_ARMS_CASE(N, Gt, cmpgt) RIGC_ARMS_CASE(N, Ge, cmpgte)
    RIGC_ARMS_CASES(1) RIGC_ARMS_CASES(2) RIGC_ARMS_CASES(3) RIGC_ARMS_CASES(4)
#undef RIGC_ARMS_CASES
#undef RIGC_ARMS_CASE
    RIGC_CASE(Halt) { return; }
#if !RIGC_COMPUTED_GOTO
    default: return;
    }
#endif
#undef RIGC_CASE
#undef RIGC_NEXT
}

} // namespace rigc
