//===- IR.h - rigc's SSA-like intermediate representation ----------------===//
//
// A Module holds one Function per Maya expression node. A Function is a
// straight-line list of instructions in SSA form: each instruction defines one
// float32 value, named by its position in `body` (a ValueId), and refers to
// earlier values only. There are no mutable variables and no control flow:
// the frontend if-converts every branch, so each output is a `select` tree
// over its branch values. `outputs[k].value` is the value assigned to `.O[k]`;
// an output never assigned on some path carries its init value there.
//
// Passes usually rebuild a function rather than edit it in place: see
// FunctionBuilder, which hands out ValueIds in definition order.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/Operands.h"
#include "support/Diagnostics.h"

#include "rigc/Operations.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace rigc::ir {

/// Every IR operation, one per row of runtime/include/rigc/Operations.def
/// in its order, so static_cast<unsigned>(op) indexes rigc::ops::kTable.
enum class Op : uint8_t {
#define RIGC_LEAF(ENUM, MNEMONIC) ENUM,
#define RIGC_OPERATION(ENUM, MNEMONIC, ARITY, KIND, RESULT, BYTE, SEM, FLAGS, MAYA) ENUM,
#define RIGC_TABLE(ENUM, MNEMONIC, BYTE, SEM, FLAGS) ENUM,
#include "rigc/Operations.def"
};

using OpKind = ops::Kind;
using OpInfo = ops::Info;

constexpr unsigned kNumOps = 0
#define RIGC_LEAF(ENUM, MNEMONIC) +1
#define RIGC_OPERATION(ENUM, MNEMONIC, ARITY, KIND, RESULT, BYTE, SEM, FLAGS, MAYA) +1
#define RIGC_TABLE(ENUM, MNEMONIC, BYTE, SEM, FLAGS) +1
#include "rigc/Operations.def"
    ;
static_assert(kNumOps == ops::kCount);

/// The op's row of the operation table.
inline const OpInfo &opInfo(Op op) { return ops::kTable[static_cast<unsigned>(op)]; }
inline const char *mnemonic(Op op) { return opInfo(op).mnemonic; }
inline unsigned arity(Op op) { return opInfo(op).arity; }
/// Looks an op up by its textual mnemonic; false when there is none.
bool lookupOp(std::string_view mnemonic, Op &out);
/// The op a Maya built-in call `name(...)` lowers to (a row's Maya name);
/// false when unknown.
bool lookupBuiltin(std::string_view name, Op &out);
/// Ops whose result does not depend on operand order, for every operand,
/// NaN and signed zero included (a NaN result may differ in sign or
/// payload): the table's Commutative flag. Not min and max: min(NaN, 1) is
/// 1, min(1, NaN) is NaN, and min(-0, 0) is 0 while min(0, -0) is -0.
inline bool isCommutative(Op op) { return opInfo(op).flags & ops::Commutative; }
/// Is the op's result a MEL int, given whether all its operands are?
inline bool resultIsInt(Op op, bool operandsInt) {
  const ops::Result rule = opInfo(op).result;
  return rule == ops::Int || (rule == ops::AsOperands && operandsInt);
}
/// Ops that call a libm function that is not correctly rounded.
inline bool callsInexactLibm(Op op) { return opInfo(op).flags & ops::InexactLibm; }
/// Ops with a table (Function::tables[Instr::index]) besides their operand.
inline bool hasTable(Op op) { return opInfo(op).kind == ops::Table; }

using ValueId = uint32_t;
constexpr ValueId kNoValue = ~0u;

// The fields are ordered so that no padding falls between them (48 bytes
// instead of 56): a function is mostly its instructions.
struct Instr {
  Op op = Op::Const;
  float imm = 0.0f;        ///< Const: the value
  uint32_t index = 0;      ///< Input: the input index (.I[index]); a table op
                           ///< (curve): its table, Function::tables[index]
  SourceLoc loc;           ///< where the frontend built it from, if known
  Operands operands;       ///< inline up to four (ir/Operands.h)
};

struct InputDecl {
  std::string plug;        ///< e.g. "RightShoulder.rotateY"; may be empty
};

struct OutputDecl {
  std::string plug;        ///< e.g. "RightBack_AUTO.rotateX"; may be empty
  float init = 0.0f;       ///< value when the expression does not assign it
  ValueId value = kNoValue;
};

struct Function {
  std::string name;                 ///< unique in its module, e.g. "RightBack_AUTO_rotateX"
  std::vector<InputDecl> inputs;    ///< .I[0] .. .I[n-1]
  std::vector<OutputDecl> outputs;  ///< .O[0] .. .O[m-1]
  std::vector<Instr> body;
  /// The tables of the table operations (curve: a resolved animation curve,
  /// rigc/Curve.h), named by their instructions' `index`.
  std::vector<std::vector<float>> tables;
  SourceLoc loc;                    ///< the expression's start in its source
  std::string source;               ///< the expression text as written (for emitters)

  const Instr &at(ValueId v) const { return body[v]; }
  /// Instructions (not counting input/const leaves): the "instructions per
  /// expression" figure of the seed talk.
  unsigned countOperations() const;
};

struct Module {
  std::vector<Function> functions;
};

/// Appends instructions to a function, handing out ValueIds.
class FunctionBuilder {
public:
  explicit FunctionBuilder(Function &f) : f_(f) {}
  ValueId constant(float v, SourceLoc loc = {});
  ValueId input(uint32_t index, SourceLoc loc = {});
  ValueId op(Op op, Operands operands, SourceLoc loc = {});
  /// A table operation on `x` with a new table of the function (curve: the
  /// float table of rigc/Curve.h, e.g. from ir::resolveCurve). The table is
  /// not checked here; the verifier checks it.
  ValueId table(Op op, std::vector<float> table, ValueId x, SourceLoc loc = {});
  Function &function() { return f_; }

private:
  Function &f_;
};

/// The outputs-first liveness walk, for every pass and emitter that needs
/// it: how many uses each value has among the values the outputs reach (an
/// output counts as a use; a dead user does not). Zero means dead.
std::vector<unsigned> liveUseCounts(const Function &f);

/// Makes a name usable as an IR function name: [A-Za-z0-9_] only.
std::string sanitizeName(std::string_view plug);

/// Hands out names unique among those handed out so far: a name taken
/// already gets the first free `_2`, `_3`, ... suffix. The next suffix to try
/// is remembered per name, so n expressions with one name cost O(n) lookups,
/// not the O(n^2) of probing from `_2` each time.
class UniqueNames {
public:
  std::string make(const std::string &name);

private:
  std::unordered_set<std::string> taken_;
  std::unordered_map<std::string, unsigned> nextSuffix_;
};

} // namespace rigc::ir
