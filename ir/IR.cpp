#include "ir/IR.h"

#include <cctype>
#include <cstring>

namespace rigc::ir {

static const OpInfo kOpTable[] = {
#define IR_OP(ENUM, MNEMONIC, ARITY, KIND) {Op::ENUM, MNEMONIC, ARITY, OpKind::KIND},
#include "ir/Ops.def"
};

const OpInfo &opInfo(Op op) { return kOpTable[static_cast<unsigned>(op)]; }

bool lookupOp(std::string_view name, Op &out) {
  for (const OpInfo &info : kOpTable) {
    if (name == info.mnemonic) {
      out = info.op;
      return true;
    }
  }
  return false;
}

bool lookupBuiltin(std::string_view name, Op &out) {
  for (const OpInfo &info : kOpTable) {
    if (info.kind == OpKind::Builtin && name == info.mnemonic) {
      out = info.op;
      return true;
    }
  }
  return false;
}

bool isCommutative(Op op) {
  switch (op) {
  case Op::Add: case Op::Mul: case Op::CmpEq: case Op::CmpNe:
  case Op::And: case Op::Or: case Op::Min: case Op::Max: case Op::Hypot:
    return true;
  default:
    return false;
  }
}

unsigned Function::countOperations() const {
  // Count only what the output trees reach, so dead leftovers do not inflate
  // the figure at -O0.
  std::vector<char> live(body.size(), 0);
  for (const OutputDecl &o : outputs)
    if (o.value != kNoValue && o.value < body.size())
      live[o.value] = 1;
  unsigned n = 0;
  for (size_t i = body.size(); i-- > 0;) {
    if (!live[i])
      continue;
    const Instr &in = body[i];
    if (in.op != Op::Const && in.op != Op::Input)
      ++n;
    for (ValueId v : in.operands)
      if (v < body.size())
        live[v] = 1;
  }
  return n;
}

ValueId FunctionBuilder::constant(float v, SourceLoc loc) {
  Instr in;
  in.op = Op::Const;
  in.imm = v;
  in.loc = loc;
  f_.body.push_back(std::move(in));
  return static_cast<ValueId>(f_.body.size() - 1);
}

ValueId FunctionBuilder::input(uint32_t index, SourceLoc loc) {
  Instr in;
  in.op = Op::Input;
  in.index = index;
  in.loc = loc;
  f_.body.push_back(std::move(in));
  return static_cast<ValueId>(f_.body.size() - 1);
}

ValueId FunctionBuilder::op(Op op, std::vector<ValueId> operands, SourceLoc loc) {
  Instr in;
  in.op = op;
  in.operands = std::move(operands);
  in.loc = loc;
  f_.body.push_back(std::move(in));
  return static_cast<ValueId>(f_.body.size() - 1);
}

bool structurallyEqual(const Function &f, ValueId a, ValueId b) {
  if (a == b)
    return true;
  const Instr &x = f.body[a];
  const Instr &y = f.body[b];
  if (x.op != y.op || x.operands.size() != y.operands.size())
    return false;
  if (x.op == Op::Const)
    return std::memcmp(&x.imm, &y.imm, sizeof(float)) == 0;
  if (x.op == Op::Input)
    return x.index == y.index;
  for (size_t i = 0; i < x.operands.size(); ++i)
    if (!structurallyEqual(f, x.operands[i], y.operands[i]))
      return false;
  return true;
}

std::string sanitizeName(std::string_view plug) {
  std::string s;
  for (char c : plug)
    s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])))
    s.insert(s.begin(), '_');
  return s;
}

} // namespace rigc::ir
