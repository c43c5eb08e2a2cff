//===- Evaluate.cpp - the recursive and the iterative VM --------------------===//
//
// Both VMs dispatch on the node byte through cases generated from
// rigc/Opcodes.def, and compute each operation with rigc/OpSemantics.h. They
// trust the code completely: Program::load has checked it (one tree, known
// nodes, indices in range, depth and stack within format::kMaxDepth), so the
// recursion is at most kMaxDepth deep and the iterative stack cannot overflow.
//
//===----------------------------------------------------------------------===//
#include "rigc/OpSemantics.h"
#include "rigc/Program.h"

namespace rigc {

namespace {

/// What an expression's leaves read.
struct Leaves {
  const float *constants;
  const uint32_t *inputPlugs;
  const float *channels;
  float input(unsigned i) const { return channels[inputPlugs[i]]; }
};

/// Bytes in the tree starting at `pc` (for skipping the branch a select does
/// not take). A wide leaf counts as a node with its tail as one operand.
const uint8_t *skipTree(const uint8_t *pc) {
  int missing = 1;
  while (missing > 0) {
    const format::NodeInfo &info = format::nodeInfo(*pc);
    const bool wide = info.cls == format::NodeClass::WideConstant ||
                      info.cls == format::NodeClass::WideInput;
    missing += (wide ? 1 : int(info.arity)) - 1;
    ++pc;
  }
  return pc;
}

/// Evaluates the tree at `pc` and advances `pc` past it.
float evalRecursive(const uint8_t *&pc, const Leaves &l) {
  const uint8_t b = *pc++;
  switch (b >> 4) {
  case 0x1: return l.constants[b & 15];
  case 0x2: return l.input(b & 15);
  case 0x8: return l.constants[(b & 15u) << 4 | (*pc++ & 15u)];
  case 0x9: return l.input((b & 15u) << 4 | (*pc++ & 15u));
  default: break;
  }
  switch (b) {
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL)                                       \
  case BYTE: {                                                                                 \
    float a[ARITY];                                                                            \
    for (unsigned i = 0; i < ARITY; ++i)                                                       \
      a[i] = evalRecursive(pc, l);                                                             \
    return EVAL;                                                                               \
  }
#define RIGC_SELECT(NAME, BYTE, MNEMONIC, IR_OP)                                                \
  case BYTE: {                                                                                 \
    const float c = evalRecursive(pc, l);                                                      \
    if (sem::truthy(c)) {                                                                      \
      const float t = evalRecursive(pc, l);                                                    \
      pc = skipTree(pc);                                                                       \
      return t;                                                                                \
    }                                                                                          \
    pc = skipTree(pc);                                                                         \
    return evalRecursive(pc, l);                                                               \
  }
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP)                                          \
  case BYTE: {                                                                                 \
    const float lhs = evalRecursive(pc, l);                                                    \
    const float rhs = evalRecursive(pc, l);                                                    \
    if (sem::truthy(CMP(lhs, rhs))) {                                                          \
      const float t = evalRecursive(pc, l);                                                    \
      pc = skipTree(pc);                                                                       \
      return t;                                                                                \
    }                                                                                          \
    pc = skipTree(pc);                                                                         \
    return evalRecursive(pc, l);                                                               \
  }
#include "rigc/Opcodes.def"
  default:
    break; // unreachable for verified code
  }
  return 0.0f;
}

/// Runs prefix code from its last byte to its first with a value stack: a
/// leaf pushes, an operation pops its operands (operand 0 on top) and pushes.
float evalIterative(const uint8_t *begin, const uint8_t *end, const Leaves &l) {
  float stack[format::kMaxDepth];
  float *sp = stack;
  unsigned tail = 0; // low nibble of the wide leaf whose head comes next
  for (const uint8_t *pc = end; pc != begin;) {
    const uint8_t b = *--pc;
    switch (b >> 4) {
    case 0x1: *sp++ = l.constants[b & 15]; continue;
    case 0x2: *sp++ = l.input(b & 15); continue;
    case 0xA: tail = b & 15u; continue;
    case 0x8: *sp++ = l.constants[(b & 15u) << 4 | tail]; continue;
    case 0x9: *sp++ = l.input((b & 15u) << 4 | tail); continue;
    default: break;
    }
    switch (b) {
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL)                                       \
  case BYTE: {                                                                                 \
    float a[ARITY];                                                                            \
    for (unsigned i = 0; i < ARITY; ++i)                                                       \
      a[i] = *--sp;                                                                            \
    *sp++ = EVAL;                                                                              \
    break;                                                                                     \
  }
#define RIGC_SELECT(NAME, BYTE, MNEMONIC, IR_OP)                                                \
  case BYTE: {                                                                                 \
    const float c = sp[-1], t = sp[-2], e = sp[-3];                                            \
    sp -= 3;                                                                                   \
    *sp++ = sem::select(c, t, e);                                                              \
    break;                                                                                     \
  }
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP)                                          \
  case BYTE: {                                                                                 \
    const float lhs = sp[-1], rhs = sp[-2], t = sp[-3], e = sp[-4];                            \
    sp -= 4;                                                                                   \
    *sp++ = sem::select(CMP(lhs, rhs), t, e);                                                  \
    break;                                                                                     \
  }
#include "rigc/Opcodes.def"
    default:
      break; // unreachable for verified code
    }
  }
  return stack[0];
}

} // namespace

float Program::evaluateExpressionRecursive(uint32_t index, std::span<const float> channels) const {
  const Record &r = records_[index];
  const Leaves l{constants_.data() + r.constantBegin, inputPlugs_.data() + r.inputBegin,
                 channels.data()};
  const uint8_t *pc = code_.data() + r.codeBegin;
  return evalRecursive(pc, l);
}

float Program::evaluateExpressionIterative(uint32_t index, std::span<const float> channels) const {
  const Record &r = records_[index];
  const Leaves l{constants_.data() + r.constantBegin, inputPlugs_.data() + r.inputBegin,
                 channels.data()};
  const uint8_t *code = code_.data() + r.codeBegin;
  return evalIterative(code, code + r.codeLength, l);
}

void Program::evaluateRecursive(std::span<float> channels) const {
  for (uint32_t e = 0; e < records_.size(); ++e)
    channels[records_[e].outputPlug] = evaluateExpressionRecursive(e, channels);
}

void Program::evaluateIterative(std::span<float> channels) const {
  for (uint32_t e = 0; e < records_.size(); ++e)
    channels[records_[e].outputPlug] = evaluateExpressionIterative(e, channels);
}

} // namespace rigc
