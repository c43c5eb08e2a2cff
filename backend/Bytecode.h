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
  std::vector<std::string> inputPlugs;  ///< local input index -> plug (the i0, i1, ... of the record)
  float init = 0.0f;
  std::vector<float> constants;         ///< .c[k], numbered by first appearance in prefix order
  std::vector<uint8_t> code;            ///< prefix-order node bytes
};

/// Encodes the outputs of one function. The size and depth of every value's
/// tree are measured once for all of them (in body order, as far as the
/// outputs asked so far need), so encoding all n outputs costs the body once
/// plus the code written, not n times the body.
class FunctionEncoder {
public:
  explicit FunctionEncoder(const ir::Function &f) : f_(f) {}
  /// Encodes output `outputIndex`. Returns false and sets `error` when the
  /// tree cannot be encoded (it names the limit that was hit).
  bool encode(unsigned outputIndex, EncodedExpression &out, std::string &error);

private:
  bool measureUpTo(ir::ValueId root, std::string &error);
  size_t distinctConstants(ir::ValueId root);

  const ir::Function &f_;
  std::vector<uint64_t> size_;  ///< nodes of each measured value's tree, saturated
  std::vector<unsigned> height_; ///< and its depth
  std::string malformed_;       ///< why value malformedAt_ cannot be encoded
  ir::ValueId malformedAt_ = 0;
  // distinctConstants' scratch, kept from one output to the next.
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
