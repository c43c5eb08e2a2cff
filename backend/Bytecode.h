//===- Bytecode.h - the seed talk's node encoding, and the .rigb file -------===//
//
// One byte per node, node type in the high nibble, argument in the low nibble,
// prefix order; per-expression table of unique constants numbered by first
// appearance in that walk. The operation table (runtime/include/rigc/Operations.def,
// which the runtime shares) and docs/bytecode.md define every byte.
//
// A bytecode *expression* is one output tree: a Function with several outputs
// becomes several records, each with its output plug, the plugs its inputs
// read, its init value, constants and code.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"

#include <cstdint>
#include <string>
#include <vector>

namespace rigc::backend {

/// One output tree in the seed's encoding.
struct EncodedExpression {
  std::string outputPlug;
  /// .i[n] -> plug: with InputNumbering::Read only the inputs this output's
  /// tree reads, in the function's order (a stage's sixteen outputs each read
  /// a few of its inputs: listing all of them cost a varint each).
  std::vector<std::string> inputPlugs;
  /// The function's input numbers of inputPlugs (the IR's `input n`).
  std::vector<unsigned> inputIndices;
  /// Plugs of the function no record of it reads, listed on its first record
  /// only, so the plug table still holds every plug ir::rigPlugNames names
  /// (the generated C++ numbers plugs the same way).
  std::vector<std::string> unreadPlugs;
  float init = 0.0f;
  std::vector<float> constants;         ///< .c[k], numbered by first appearance in prefix order
  std::vector<uint8_t> code;            ///< prefix-order node bytes
};

/// Encodes the outputs of one function. The size and depth of every value's
/// tree are measured once for all of them (in body order, as far as the
/// outputs asked so far need), so encoding all n outputs costs the body once
/// plus the code written, not n times the body.
/// How a record numbers its inputs: the function's .I[n] (the JSON output,
/// whose records list the function's inputs), or only those its tree reads
/// (the .rigb).
enum class InputNumbering { Function, Read };

class FunctionEncoder {
public:
  explicit FunctionEncoder(const ir::Function &f, InputNumbering numbering = InputNumbering::Read)
      : f_(f), numbering_(numbering) {}
  /// Encodes output `outputIndex`. Returns false and sets `error` when the
  /// tree cannot be encoded (it names the limit that was hit).
  bool encode(unsigned outputIndex, EncodedExpression &out, std::string &error);

private:
  bool measureUpTo(ir::ValueId root, std::string &error);
  template <typename Visit> void walkBelow(ir::ValueId root, Visit visit);
  size_t distinctConstants(ir::ValueId root);
  std::vector<unsigned> readInputs(ir::ValueId root);

  const ir::Function &f_;
  InputNumbering numbering_;
  std::vector<uint64_t> size_;  ///< nodes of each measured value's tree, saturated
  std::vector<unsigned> height_; ///< and its depth
  std::string malformed_;       ///< why value malformedAt_ cannot be encoded
  ir::ValueId malformedAt_ = 0;
  // walkBelow's and distinctConstants' scratch, kept from one output to the next.
  std::vector<uint32_t> visited_; ///< per value: the stamp of the last walk that reached it
  uint32_t stamp_ = 0;
  std::vector<ir::ValueId> work_;
  std::vector<uint32_t> constantBits_;
};

/// Encodes output `outputIndex` of `f` (one FunctionEncoder::encode). Returns
/// false and sets `error` when the tree cannot be encoded.
bool encodeOutput(const ir::Function &f, unsigned outputIndex, EncodedExpression &out,
                  std::string &error);

} // namespace rigc::backend
