//===- Bytecode.cpp - IR output trees to the seed talk's node bytes ---------===//
//
// Walks one output's tree in prefix order and writes one byte per node from
// the table in rigc/Operations.def. The mapping from IR:
//   const / input            -> .c[k] / .i[n] (wide two-byte forms from 16 on)
//   select(cmpXX(a, b), t, e) -> the seed's compare-and-select: 0x3X a b t e
//   select(c, t, e), other c  -> the extension 0x0D c t e
//   curve(x) with its table   -> 0x7C .c[k] x, the table appended to the
//                                constant table from .c[k] on (once per
//                                table per expression)
//   any other op              -> its row's BYTE (madd 0x04, cmplt 0x43, ...)
// Constants are deduplicated by bits and numbered by first appearance in the
// walk, as on the slides. A record lists only the inputs its tree reads, in
// the function's order (so an expression that reads all of its inputs, as
// the slides' do, keeps their numbers): each of a stage's sixteen matrix
// outputs reads a few of its inputs, and listing all of them cost a varint
// each and wide leaves for the high numbers. Shared SSA values are written once per use: the
// bytecode is a tree. Size and depth are measured in one pass over the body
// (which is in dependency order) before the walk, so a huge unfolded DAG or a
// deep chain is refused without recursing into it; the finished code is then
// checked by the runtime's own format::checkCode, so the compiler never
// writes code the loader would refuse.
//
//===----------------------------------------------------------------------===//
#include "backend/Bytecode.h"

#include "rigc/Format.h"

#include <algorithm>
#include <array>
#include <bit>
#include <unordered_map>

namespace rigc::backend {

namespace {

constexpr uint8_t kNoByte = ops::kNoByte;

/// The node bytes of an IR op: its own, and a comparison's compare-and-select.
uint8_t byteOf(ir::Op op) { return ir::opInfo(op).byte; }
uint8_t selectByteOf(ir::Op op) { return ir::opInfo(op).selectByte; }

/// Is `v` a comparison a select can fuse into its compare-and-select node?
bool fusesIntoSelect(const ir::Function &f, ir::ValueId v) {
  return selectByteOf(f.at(v).op) != kNoByte;
}

class Encoder {
public:
  /// `local` renumbers the function's inputs (empty: the function's numbers).
  Encoder(const ir::Function &f, EncodedExpression &out, std::vector<unsigned> local)
      : f_(f), out_(out), local_(std::move(local)) {}

  bool leaf(uint8_t kind, uint8_t wideKind, unsigned index, const char *what) {
    if (index >= format::kMaxLeafIndex) {
      error_ = std::string("the expression needs ") + what + " " + std::to_string(index) +
               "; at most " + std::to_string(format::kMaxLeafIndex) + " fit in one expression";
      return false;
    }
    if (index < 16) {
      out_.code.push_back(uint8_t(kind << 4 | index));
    } else {
      out_.code.push_back(uint8_t(wideKind << 4 | index >> 4));
      out_.code.push_back(uint8_t(format::kKindWideTail << 4 | (index & 15)));
    }
    return true;
  }

  bool emit(ir::ValueId v) {
    const ir::Instr &in = f_.at(v);
    switch (in.op) {
    case ir::Op::Const: {
      const uint32_t bits = std::bit_cast<uint32_t>(in.imm);
      auto it = std::find(constantBits_.begin(), constantBits_.end(), bits);
      unsigned k = unsigned(it - constantBits_.begin());
      if (it == constantBits_.end()) {
        constantBits_.push_back(bits);
        out_.constants.push_back(in.imm);
      }
      return leaf(format::kKindConstant, format::kKindWideConstant, k, "constant");
    }
    case ir::Op::Input:
      return leaf(format::kKindInput, format::kKindWideInput,
                  in.index < local_.size() ? local_[in.index] : in.index, "input");
    case ir::Op::Select: {
      const ir::ValueId cond = in.operands[0];
      if (fusesIntoSelect(f_, cond)) {
        out_.code.push_back(selectByteOf(f_.at(cond).op));
        return emit(f_.at(cond).operands[0]) && emit(f_.at(cond).operands[1]) &&
               emit(in.operands[1]) && emit(in.operands[2]);
      }
      out_.code.push_back(byteOf(ir::Op::Select));
      break;
    }
    default: {
      if (ir::hasTable(in.op))
        return emitTable(in);
      const uint8_t b = byteOf(in.op);
      if (b == kNoByte) {
        error_ = std::string("op '") + ir::mnemonic(in.op) + "' has no bytecode";
        return false;
      }
      out_.code.push_back(b);
      break;
    }
    }
    for (ir::ValueId operand : in.operands)
      if (!emit(operand))
        return false;
    return true;
  }

  /// A table op: its byte, the leaf naming its table's first constant, x.
  bool emitTable(const ir::Instr &in) {
    if (in.index >= f_.tables.size()) {
      error_ = std::string("'") + ir::mnemonic(in.op) + "' names table " + std::to_string(in.index) +
               ", which the function does not have";
      return false;
    }
    auto [it, fresh] = tableStart_.emplace(in.index, unsigned(out_.constants.size()));
    if (fresh) {
      const std::vector<float> &table = f_.tables[in.index];
      if (out_.constants.size() + table.size() > format::kMaxLeafIndex) {
        error_ = "the expression needs " + std::to_string(out_.constants.size() + table.size()) +
                 " constants with its curve tables; at most " +
                 std::to_string(format::kMaxLeafIndex) + " fit in one expression";
        return false;
      }
      for (float v : table) {
        constantBits_.push_back(std::bit_cast<uint32_t>(v));
        out_.constants.push_back(v);
      }
    }
    out_.code.push_back(byteOf(in.op));
    return leaf(format::kKindConstant, format::kKindWideConstant, it->second, "constant") &&
           emit(in.operands[0]);
  }

  std::string error_;

private:
  const ir::Function &f_;
  EncodedExpression &out_;
  std::vector<uint32_t> constantBits_;
  std::unordered_map<uint32_t, unsigned> tableStart_; ///< table -> its first .c index
  std::vector<unsigned> local_; ///< function input -> its .i index
};

/// Node counts are added up to this and no further: anything above it is
/// refused anyway, and the sums of a DAG that unfolds exponentially never
/// overflow. A count that reached it prints as "more than kMaxCountedNodes".
constexpr uint64_t kMaxCountedNodes = 1000000000000; // 10^12
constexpr uint64_t kSaturate = kMaxCountedNodes + 1;

} // namespace

/// Visits each value of the DAG below `root` (the root too) once. The
/// scratch lives in the encoder: a visit stamp per value (a new stamp per
/// walk, so nothing is cleared); no hash set is built per output.
template <typename Visit> void FunctionEncoder::walkBelow(ir::ValueId root, Visit visit) {
  if (visited_.size() != f_.body.size())
    visited_.assign(f_.body.size(), 0);
  const uint32_t stamp = ++stamp_;
  work_.assign(1, root);
  visited_[root] = stamp;
  while (!work_.empty()) {
    const ir::Instr &in = f_.at(work_.back());
    work_.pop_back();
    visit(in);
    for (ir::ValueId o : in.operands)
      if (visited_[o] != stamp) {
        visited_[o] = stamp;
        work_.push_back(o);
      }
  }
}

/// The distinct constants (by bits) of the tree below `root`: the size of
/// its constant table. A walk of the DAG, each value once, so it costs no
/// more than the code the output's encoding will write.
size_t FunctionEncoder::distinctConstants(ir::ValueId root) {
  constantBits_.clear();
  walkBelow(root, [&](const ir::Instr &in) {
    if (in.op == ir::Op::Const)
      constantBits_.push_back(std::bit_cast<uint32_t>(in.imm));
  });
  std::sort(constantBits_.begin(), constantBits_.end());
  return static_cast<size_t>(std::unique(constantBits_.begin(), constantBits_.end()) -
                             constantBits_.begin());
}

/// The function inputs the tree below `root` reads, in the function's order.
std::vector<unsigned> FunctionEncoder::readInputs(ir::ValueId root) {
  std::vector<bool> read(f_.inputs.size(), false);
  walkBelow(root, [&](const ir::Instr &in) {
    if (in.op == ir::Op::Input && in.index < read.size())
      read[in.index] = true;
  });
  std::vector<unsigned> inputs;
  for (unsigned n = 0; n < read.size(); ++n)
    if (read[n])
      inputs.push_back(n);
  return inputs;
}

/// Checks the IR the walk relies on and measures each value's tree as the
/// encoding will have it: nodes (leaves counted once; kSaturate when more
/// than kMaxCountedNodes) and depth.
/// Values are measured in body order, once for all the function's outputs
/// and only as far as the latest output needs: measuring up to each root
/// again made a function with n outputs cost n times its body.
bool FunctionEncoder::measureUpTo(ir::ValueId root, std::string &error) {
  if (!malformed_.empty() && root >= malformedAt_) {
    error = malformed_;
    return false;
  }
  for (ir::ValueId v = static_cast<ir::ValueId>(size_.size()); v <= root; ++v) {
    const ir::Instr &in = f_.at(v);
    if (unsigned(in.op) >= ir::kNumOps || in.operands.size() != ir::arity(in.op))
      malformed_ = "%" + std::to_string(v) + " is malformed (unknown op or wrong operand count)";
    for (ir::ValueId o : in.operands)
      if (malformed_.empty() && o >= v)
        malformed_ = "%" + std::to_string(v) + " uses %" + std::to_string(o) + ", not an earlier value";
    if (!malformed_.empty()) {
      malformedAt_ = v;
      error = malformed_;
      return false;
    }
    // A select absorbs a comparison condition: its operands are the comparison's two
    // plus then/else, and the comparison node itself disappears.
    uint64_t s = 1;
    unsigned h = 0;
    auto addChild = [&](ir::ValueId c) {
      s = std::min(kSaturate, s + size_[c]);
      h = std::max(h, height_[c]);
    };
    if (in.op == ir::Op::Select && fusesIntoSelect(f_, in.operands[0])) {
      const ir::Instr &cmp = f_.at(in.operands[0]);
      for (ir::ValueId c : {cmp.operands[0], cmp.operands[1], in.operands[1], in.operands[2]})
        addChild(c);
    } else {
      for (ir::ValueId c : in.operands)
        addChild(c);
    }
    if (ir::hasTable(in.op)) { // the leaf naming the table: one node, at most two bytes
      s = std::min(kSaturate, s + 2);
      h = std::max(h, 1u);
    }
    size_.push_back(s);
    height_.push_back(h + 1);
  }
  return true;
}

bool FunctionEncoder::encode(unsigned outputIndex, EncodedExpression &out, std::string &error) {
  const ir::Function &f = f_;
  out = EncodedExpression();
  // Built only for an error: the success path makes no message strings.
  auto where = [&f] { return "expression '@" + f.name + "'"; };
  if (outputIndex >= f.outputs.size()) {
    error = where() + " has no output " + std::to_string(outputIndex);
    return false;
  }
  const ir::OutputDecl &o = f.outputs[outputIndex];
  if (o.value == ir::kNoValue || o.value >= f.body.size()) {
    error = where() + ": output " + std::to_string(outputIndex) + " has no value";
    return false;
  }
  if (f.inputs.size() > format::kMaxLeafIndex) {
    error = where() + " has " + std::to_string(f.inputs.size()) + " inputs; at most " +
            std::to_string(format::kMaxLeafIndex) + " fit in one expression";
    return false;
  }
  if (!measureUpTo(o.value, error)) {
    error = where() + ": " + error;
    return false;
  }
  const uint64_t nodes = size_[o.value];
  const unsigned depth = height_[o.value];
  if (nodes > format::kMaxCodeLength) {
    const std::string count = nodes > kMaxCountedNodes
                                  ? "more than " + std::to_string(kMaxCountedNodes)
                                  : std::to_string(nodes);
    error = where() + ": output " + std::to_string(outputIndex) + " unfolds to " + count +
            " nodes; at most " + std::to_string(format::kMaxCodeLength) +
            " bytes of code fit in one expression";
    return false;
  }
  // Before the walk, so the message has the table's size, not the first
  // index past it. Only for a tree that fits: its DAG is then small.
  if (const size_t constants = distinctConstants(o.value); constants > format::kMaxLeafIndex) {
    error = where() + ": output " + std::to_string(outputIndex) + " uses " +
            std::to_string(constants) + " distinct constants; at most " +
            std::to_string(format::kMaxLeafIndex) + " fit in one expression";
    return false;
  }
  if (depth > format::kMaxDepth) {
    error = where() + ": output " + std::to_string(outputIndex) + " nests " + std::to_string(depth) +
            " deep; the VMs allow at most " + std::to_string(format::kMaxDepth);
    return false;
  }
  out.outputPlug = o.plug;
  out.init = o.init;
  std::vector<unsigned> local;
  if (numbering_ == InputNumbering::Read) {
    out.inputIndices = readInputs(o.value);
    local.assign(f.inputs.size(), 0);
    for (unsigned n = 0; n < out.inputIndices.size(); ++n)
      local[out.inputIndices[n]] = n;
  } else {
    for (unsigned n = 0; n < f.inputs.size(); ++n)
      out.inputIndices.push_back(n);
  }
  for (unsigned n : out.inputIndices)
    out.inputPlugs.push_back(f.inputs[n].plug);
  out.code.reserve(size_t(nodes));
  Encoder enc(f, out, std::move(local));
  if (!enc.emit(o.value)) {
    error = where() + ": " + enc.error_;
    out = EncodedExpression();
    return false;
  }
  format::CodeShape shape;
  std::string message;
  if (!format::checkCode(out.code, out.constants, unsigned(out.inputPlugs.size()),
                         shape, message)) {
    error = where() + ": " + message;
    out = EncodedExpression();
    return false;
  }
  return true;
}

bool encodeOutput(const ir::Function &f, unsigned outputIndex, EncodedExpression &out,
                  std::string &error) {
  return FunctionEncoder(f).encode(outputIndex, out, error);
}

} // namespace rigc::backend
