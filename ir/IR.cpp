#include "ir/IR.h"

#include <algorithm>
#include <cctype>

namespace rigc::ir {

bool lookupOp(std::string_view name, Op &out) {
  for (unsigned i = 0; i < kNumOps; ++i) {
    if (name == ops::kTable[i].mnemonic) {
      out = static_cast<Op>(i);
      return true;
    }
  }
  return false;
}

bool lookupBuiltin(std::string_view name, Op &out) {
  for (unsigned i = 0; i < kNumOps; ++i) {
    if (!name.empty() && name == ops::mayaName(ops::kTable[i])) {
      out = static_cast<Op>(i);
      return true;
    }
  }
  return false;
}

std::vector<unsigned> liveUseCounts(const Function &f) {
  std::vector<char> live(f.body.size(), 0);
  std::vector<unsigned> uses(f.body.size(), 0);
  for (const OutputDecl &o : f.outputs)
    if (o.value < f.body.size()) {
      live[o.value] = 1;
      ++uses[o.value];
    }
  for (size_t i = f.body.size(); i-- > 0;) {
    if (!live[i])
      continue;
    for (ValueId v : f.body[i].operands)
      if (v < f.body.size()) {
        live[v] = 1;
        ++uses[v];
      }
  }
  return uses;
}

unsigned Function::countOperations() const {
  // Count only what the output trees reach, so dead leftovers do not inflate
  // the figure at -O0.
  const std::vector<unsigned> uses = liveUseCounts(*this);
  unsigned n = 0;
  for (size_t i = 0; i < body.size(); ++i)
    if (uses[i] != 0 && body[i].op != Op::Const && body[i].op != Op::Input)
      ++n;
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

ValueId FunctionBuilder::op(Op op, Operands operands, SourceLoc loc) {
  Instr in;
  in.op = op;
  in.operands = std::move(operands);
  in.loc = loc;
  f_.body.push_back(std::move(in));
  return static_cast<ValueId>(f_.body.size() - 1);
}

ValueId FunctionBuilder::table(Op op, std::vector<float> table, ValueId x, SourceLoc loc) {
  Instr in;
  in.op = op;
  in.index = static_cast<uint32_t>(f_.tables.size());
  in.operands = {x};
  in.loc = loc;
  f_.tables.push_back(std::move(table));
  f_.body.push_back(std::move(in));
  return static_cast<ValueId>(f_.body.size() - 1);
}

std::string sanitizeName(std::string_view plug) {
  std::string s;
  for (char c : plug)
    s += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])))
    s.insert(s.begin(), '_');
  return s;
}

std::string UniqueNames::make(const std::string &name) {
  if (taken_.insert(name).second)
    return name;
  unsigned &next = nextSuffix_.try_emplace(name, 2).first->second;
  for (;; ++next) {
    std::string candidate = name + "_" + std::to_string(next);
    if (taken_.insert(candidate).second) {
      ++next;
      return candidate;
    }
  }
}

} // namespace rigc::ir
