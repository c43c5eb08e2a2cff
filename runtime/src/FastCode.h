//===- FastCode.h - the FastProgram's instructions, shared by its builders and kernels ===//
//
// Private to the runtime. A FastProgram is built in three steps, each in its
// own file, and run by two kernels:
//
//   FastTranslate.cpp  each expression's prefix tree -> tagged instructions,
//                      with the affine-chain peephole
//   FastSchedule.cpp   dependency levels, groups of pure-affine expressions,
//                      hoisting of select arms, groups of compare-and-selects
//   FastProgram.cpp    the constructor: the steps above, then tag resolution
//                      into frame indices (scalar) and base selectors (batch)
//   FastScalar.cpp     the scalar loop (computed goto)
//   FastBatch.cpp      the batch kernel (vector extensions, AVX2 and 128-bit)
//
// What an Instruction's payload means is named by its op: an operation's
// `src` operands, an Affine's `chain`, a Group's `group`, a SelGroup's
// `selects` (rigc/FastProgram.h).
//
//===----------------------------------------------------------------------===//
#pragma once

#include "rigc/FastProgram.h"
#include "rigc/Format.h"

#include <array>
#include <cstdint>
#include <vector>

namespace rigc::fast {

using Instruction = FastProgram::Instruction;

enum Opcode : uint8_t {
#define RIGC_OPERATION(ENUM, MNEMONIC, ARITY, KIND, RESULT, BYTE, SEM, FLAGS, MAYA) Op##ENUM,
#define RIGC_COMPARISON(ENUM, MNEMONIC, SHORT, OPERATOR, BYTE, SEM, FLAGS) Op##ENUM, OpSel##SHORT,
#define RIGC_TABLE(ENUM, MNEMONIC, BYTE, SEM, FLAGS) Op##ENUM, ///< src[0] x, src[1] table offset
#include "rigc/Operations.def"
  OpMove,   ///< dst = src[0]
  OpAffine, ///< an affine chain: `chain` (see FastProgram.cpp)
  OpGroup,  ///< a group of pure-affine expressions: `group`
  // The scalar code's groups, one opcode per (terms, constant) so each has
  // its own unrolled loop and its own dispatch: OpGroupFirst + (terms-1)*2 +
  // constant; C: constants inline. Every scalar group has a start (-0.0 for
  // a member without one: FastSchedule.cpp).
  OpG1, OpG1C, OpG2, OpG2C, OpG3, OpG3C, OpG4, OpG4C,
  OpGroupFirst = OpG1,
  OpGroupLast = OpG4C,
  OpSelGroup, ///< a group of compare-and-selects: `selects`
  OpSelArms,  ///< a group of compare-and-selects of affine arms: `arms`
  // The scalar code's SelArms groups, one opcode per term count and
  // comparison (the schedule makes < and <= > and >=): OpSelArmsFirst +
  // (terms - 1) * 4 + selectArmsComparison(compare).
  OpSA1Eq, OpSA1Ne, OpSA1Gt, OpSA1Ge, OpSA2Eq, OpSA2Ne, OpSA2Gt, OpSA2Ge,
  OpSA3Eq, OpSA3Ne, OpSA3Gt, OpSA3Ge, OpSA4Eq, OpSA4Ne, OpSA4Gt, OpSA4Ge,
  OpSelArmsFirst = OpSA1Eq,
  OpSelArmsLast = OpSA4Ge, // (the next opcode follows it)
  OpHalt,   ///< end of the code
  kOpcodeCount
};

constexpr uint8_t kNoOpcode = 0xFF;
/// An affine chain's start when it has none (a mul heads it, not a madd).
constexpr uint32_t kNoStart = ~0u;
constexpr unsigned kMaxGroupTerms = 4;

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

/// Operands an instruction reads from `src` (an affine chain's and a group's
/// are elsewhere: 0).
inline unsigned sourceCount(uint8_t op) {
  switch (op) {
#define RIGC_OPERATION(ENUM, MNEMONIC, ARITY, KIND, RESULT, BYTE, SEM, FLAGS, MAYA) case Op##ENUM: return ARITY;
#define RIGC_COMPARISON(ENUM, MNEMONIC, SHORT, OPERATOR, BYTE, SEM, FLAGS)                      \
  case Op##ENUM: return 2;                                                                     \
  case OpSel##SHORT: return 4;
#define RIGC_TABLE(ENUM, MNEMONIC, BYTE, SEM, FLAGS) case Op##ENUM: return 1; // src[1]: a table offset
#include "rigc/Operations.def"
  case OpMove: return 1;
  default: return 0;
  }
}

/// A SelArms group's comparison (OpSelEq, OpSelNe, OpSelGt, OpSelGe) as 0..3.
inline unsigned selectArmsComparison(uint32_t compare) {
  return compare == OpSelEq ? 0 : compare == OpSelNe ? 1 : compare == OpSelGt ? 2 : 3;
}

/// The rig's expressions as tagged instructions, before scheduling.
struct Translation {
  std::vector<std::vector<Instruction>> expressions; ///< per expression, file order
  std::vector<uint32_t> terms;  ///< affine chains' (x, k) operand pairs, tagged
  std::vector<float> constants; ///< each distinct bit pattern once: kConstTag | index
  std::vector<float> tables;    ///< the table operations' tables; src[1] is an offset here
  uint32_t maxTemps = 0;        ///< stack temporaries any expression needs
};

/// FastTranslate.cpp: every expression of a verified program, in file order.
Translation translate(const Program &program);

/// The code one kernel runs, operands still tagged.
struct Schedule {
  std::vector<Instruction> code; ///< ends with a Halt
  std::vector<uint32_t> groups;  ///< the groups' records
  uint32_t hoisted = 0;          ///< hoisted temporaries a chunk needs at most
  uint32_t groupedExpressions = 0;
};

/// FastSchedule.cpp: each expression's dependency level (1 + the highest
/// level of the expressions whose outputs it reads).
std::vector<uint32_t> dependencyLevels(const Program &program);

/// FastSchedule.cpp: the translation's code in levels, grouped, hoisting at
/// most `hoistLimit` temporaries per chunk of a level, with `selectArms`
/// making compare-and-selects of two affine arms SelArms groups and with
/// `startEveryGroup` giving start-less group members a -0.0 start (both the
/// scalar code's). Appends renamed copies of chains' terms to `t.terms` and,
/// with `startEveryGroup`, -0.0 to `t.constants` unless there.
Schedule schedule(Translation &t, const std::vector<uint32_t> &level, uint32_t hoistLimit,
                  bool selectArms, bool startEveryGroup);

} // namespace rigc::fast
