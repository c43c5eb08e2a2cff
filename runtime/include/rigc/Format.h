//===- Format.h - the .rigb layout and the node table, for reader and writer ===//
//
// What the compiler's writer (backend/RigFile.cpp) and the runtime's loader
// (rigc/Program.h) must agree on: the file's magic, version and fixed sizes,
// the limits the verifier enforces, the per-byte node table generated from
// rigc/Opcodes.def, the plug-name hash, and the check of one expression's
// code. docs/bytecode.md describes every byte; this header is the same thing
// as code. Standard library only.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace rigc::format {

// File layout (little-endian, every section 4-byte aligned; see docs/bytecode.md).
inline constexpr uint8_t kMagic[4] = {'R', 'I', 'G', 'B'};
inline constexpr uint16_t kVersion = 1;
inline constexpr uint8_t kLittleEndian = 1;       ///< the only endianness flag accepted
inline constexpr size_t kHeaderSize = 32;
inline constexpr size_t kPlugEntrySize = 12;      ///< u32 hash, u32 name offset, u32 name length
inline constexpr size_t kRecordHeaderSize = 16;   ///< see docs/bytecode.md "Expression record"

// Limits the verifier enforces (and the encoder respects).
inline constexpr unsigned kMaxDepth = 64;          ///< recursion depth and value-stack depth
inline constexpr unsigned kMaxLeafIndex = 256;     ///< constants / inputs per expression
inline constexpr unsigned kMaxCodeLength = 65535;  ///< bytes of code per expression (u16)
inline constexpr uint32_t kMaxPlugs = 1u << 20;
inline constexpr uint32_t kMaxExpressions = 1u << 20;
inline constexpr uint32_t kMaxNameLength = 1024;

/// How a node byte behaves, generated from rigc/Opcodes.def.
enum class NodeClass : uint8_t {
  Invalid,        ///< reserved byte: refused by the verifier
  Operation,      ///< eager: evaluate `arity` operands, then the op
  Select,         ///< cond, then, else
  CompareSelect,  ///< lhs, rhs, then, else
  Constant,       ///< .c[arg]
  Input,          ///< .i[arg]
  WideConstant,   ///< .c[arg*16 + next.arg]
  WideInput,      ///< .i[arg*16 + next.arg]
  WideTail,       ///< part of the preceding wide leaf
};

struct NodeInfo {
  NodeClass cls = NodeClass::Invalid;
  uint8_t arity = 0;              ///< value operands (0 for leaves)
  const char *mnemonic = nullptr; ///< IR spelling; for CompareSelect the comparison's
};

namespace detail {
constexpr std::array<NodeInfo, 256> buildNodeTable() {
  std::array<NodeInfo, 256> t{};
  for (unsigned arg = 0; arg < 16; ++arg) {
    t[0x10 | arg] = {NodeClass::Constant, 0, "const"};
    t[0x20 | arg] = {NodeClass::Input, 0, "input"};
    t[0x80 | arg] = {NodeClass::WideConstant, 0, "const"};
    t[0x90 | arg] = {NodeClass::WideInput, 0, "input"};
    t[0xA0 | arg] = {NodeClass::WideTail, 0, "tail"};
  }
#define RIGC_OP(NAME, BYTE, ARITY, MNEMONIC, IR_OP, EVAL) t[BYTE] = {NodeClass::Operation, ARITY, MNEMONIC};
#define RIGC_SELECT(NAME, BYTE, MNEMONIC, IR_OP) t[BYTE] = {NodeClass::Select, 3, MNEMONIC};
#define RIGC_CMPSEL(NAME, BYTE, MNEMONIC, IR_CMP, CMP) t[BYTE] = {NodeClass::CompareSelect, 4, MNEMONIC};
#include "rigc/Opcodes.def"
  return t;
}
} // namespace detail

inline constexpr std::array<NodeInfo, 256> kNodeTable = detail::buildNodeTable();
inline const NodeInfo &nodeInfo(uint8_t byte) { return kNodeTable[byte]; }

/// FNV-1a, 32 bits: the stable "unique joint hash name" of a plug.
constexpr uint32_t fnv1a32(std::string_view s) {
  uint32_t h = 2166136261u;
  for (char c : s) {
    h ^= static_cast<uint8_t>(c);
    h *= 16777619u;
  }
  return h;
}

/// What checkCode measured.
struct CodeShape {
  unsigned nodes = 0;           ///< a wide leaf counts once
  unsigned recursionDepth = 0;  ///< nodes on the longest root-to-leaf path
  unsigned stackDepth = 0;      ///< values the iterative VM holds at most
};

/// Checks that `code` is exactly one well-formed prefix tree: every byte a
/// node of the table, wide leaves paired with their tails, leaf indices below
/// `constantCount` / `inputCount`, no bytes after the tree, and both depths
/// within kMaxDepth. On failure returns false and a message naming the byte.
/// Never reads outside `code` and never recurses; allocates only the message.
bool checkCode(std::span<const uint8_t> code, unsigned constantCount, unsigned inputCount,
               CodeShape &shape, std::string &message);

} // namespace rigc::format
