//===- Program.cpp - the .rigb loader and its verifier ---------------------===//
//
// Reads the layout of docs/bytecode.md with a bounds-checked cursor, so no
// field is read before the check that it is inside the buffer. Counts are
// checked against the bytes left before anything is sized from them, so a
// huge count is refused rather than allocated. The program is built into a
// fresh object and moved into `out` only when everything passed.
//
//===----------------------------------------------------------------------===//
#include "rigc/Program.h"

#include <algorithm>
#include <bit>
#include <utility>

namespace rigc {

const char *loadErrorName(LoadError e) {
  switch (e) {
  case LoadError::None: return "none";
  case LoadError::Truncated: return "truncated";
  case LoadError::BadMagic: return "bad-magic";
  case LoadError::UnsupportedVersion: return "unsupported-version";
  case LoadError::BadEndianness: return "bad-endianness";
  case LoadError::BadHeader: return "bad-header";
  case LoadError::CountTooLarge: return "count-too-large";
  case LoadError::BadPlug: return "bad-plug";
  case LoadError::BadExpression: return "bad-expression";
  case LoadError::BadCode: return "bad-code";
  case LoadError::NotInDependencyOrder: return "not-in-dependency-order";
  case LoadError::DuplicateOutput: return "duplicate-output";
  }
  return "unknown";
}

namespace {

/// A little-endian reader that never passes the end of its buffer.
class Cursor {
public:
  explicit Cursor(std::span<const uint8_t> b) : bytes_(b) {}
  size_t offset() const { return pos_; }
  size_t left() const { return bytes_.size() - pos_; }
  bool has(size_t n) const { return n <= left(); }
  uint8_t u8() { return bytes_[pos_++]; }
  uint16_t u16() {
    uint16_t v = static_cast<uint16_t>(bytes_[pos_] | bytes_[pos_ + 1] << 8);
    pos_ += 2;
    return v;
  }
  uint32_t u32() {
    uint32_t v = uint32_t(bytes_[pos_]) | uint32_t(bytes_[pos_ + 1]) << 8 |
                 uint32_t(bytes_[pos_ + 2]) << 16 | uint32_t(bytes_[pos_ + 3]) << 24;
    pos_ += 4;
    return v;
  }
  float f32() { return std::bit_cast<float>(u32()); }
  std::span<const uint8_t> take(size_t n) {
    auto s = bytes_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  /// Skips zero padding up to 4-byte alignment; false if a pad byte is not 0.
  bool pad() {
    while (pos_ % 4 != 0)
      if (bytes_[pos_++] != 0)
        return false;
    return true;
  }

private:
  std::span<const uint8_t> bytes_;
  size_t pos_ = 0;
};

size_t padded(size_t n) { return (n + 3) & ~size_t(3); }

LoadStatus fail(LoadError e, std::string message) { return LoadStatus{e, std::move(message)}; }

std::string atOffset(size_t off) { return " (at byte " + std::to_string(off) + ")"; }

} // namespace

LoadStatus Program::load(std::span<const uint8_t> bytes, Program &out) {
  out = Program();
  using namespace format;
  Cursor in(bytes);
  if (!in.has(kHeaderSize))
    return fail(LoadError::Truncated, "the file has " + std::to_string(bytes.size()) +
                                          " bytes, fewer than the " + std::to_string(kHeaderSize) +
                                          "-byte header");
  for (uint8_t m : kMagic)
    if (in.u8() != m)
      return fail(LoadError::BadMagic, "not a .rigb file (the magic is not 'RIGB')");
  const uint16_t version = in.u16();
  if (version != kVersion)
    return fail(LoadError::UnsupportedVersion, "version " + std::to_string(version) +
                                                   " is not supported (this runtime reads version " +
                                                   std::to_string(kVersion) + ")");
  const uint8_t endianness = in.u8();
  if (endianness != kLittleEndian)
    return fail(LoadError::BadEndianness, "endianness flag " + std::to_string(endianness) +
                                              " is not 1 (little-endian)");
  const uint8_t reserved8 = in.u8();
  const uint32_t fileSize = in.u32();
  const uint32_t plugCount = in.u32();
  const uint32_t expressionCount = in.u32();
  const uint32_t nameBytes = in.u32();
  const uint16_t declaredRecursion = in.u16();
  const uint16_t declaredStack = in.u16();
  const uint32_t reserved32 = in.u32();
  if (reserved8 != 0 || reserved32 != 0)
    return fail(LoadError::BadHeader, "reserved header fields are not zero");
  if (fileSize != bytes.size())
    return fail(fileSize > bytes.size() ? LoadError::Truncated : LoadError::BadHeader,
                "the header declares " + std::to_string(fileSize) + " bytes but the file has " +
                    std::to_string(bytes.size()));
  if (plugCount > kMaxPlugs || expressionCount > kMaxExpressions)
    return fail(LoadError::CountTooLarge, std::to_string(plugCount) + " plugs and " +
                                              std::to_string(expressionCount) +
                                              " expressions exceed the limits (" +
                                              std::to_string(kMaxPlugs) + ", " +
                                              std::to_string(kMaxExpressions) + ")");
  const uint64_t fixedBytes = uint64_t(plugCount) * kPlugEntrySize + padded(nameBytes) +
                              uint64_t(expressionCount) * kRecordHeaderSize;
  if (fixedBytes > in.left())
    return fail(LoadError::CountTooLarge,
                std::to_string(plugCount) + " plugs, " + std::to_string(nameBytes) +
                    " name bytes and " + std::to_string(expressionCount) +
                    " expressions cannot fit in the " + std::to_string(in.left()) +
                    " bytes after the header");

  Program p;
  // Plug table, then the name pool it points into.
  std::vector<uint32_t> hashes(plugCount);
  p.nameBegin_.resize(plugCount);
  p.nameLength_.resize(plugCount);
  for (uint32_t i = 0; i < plugCount; ++i) {
    hashes[i] = in.u32();
    p.nameBegin_[i] = in.u32();
    p.nameLength_[i] = in.u32();
  }
  const size_t poolOffset = in.offset();
  auto pool = in.take(nameBytes);
  if (!in.pad())
    return fail(LoadError::BadHeader, "name pool padding is not zero" + atOffset(in.offset() - 1));
  p.names_.assign(pool.begin(), pool.end());
  for (uint32_t i = 0; i < plugCount; ++i) {
    const uint64_t begin = p.nameBegin_[i], length = p.nameLength_[i];
    const std::string where = "plug " + std::to_string(i);
    if (length == 0 || length > kMaxNameLength || begin + length > nameBytes)
      return fail(LoadError::BadPlug, where + ": name (offset " + std::to_string(begin) +
                                          ", length " + std::to_string(length) +
                                          ") is empty, too long or outside the " +
                                          std::to_string(nameBytes) + "-byte name pool" +
                                          atOffset(poolOffset));
    if (fnv1a32(p.plugName(i)) != hashes[i])
      return fail(LoadError::BadPlug, where + " '" + std::string(p.plugName(i)) +
                                          "': its hash does not match its name");
  }
  // Names are unique: sort indices by (hash, name) and compare neighbours.
  std::vector<uint32_t> order(plugCount);
  for (uint32_t i = 0; i < plugCount; ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return hashes[a] != hashes[b] ? hashes[a] < hashes[b] : p.plugName(a) < p.plugName(b);
  });
  for (uint32_t k = 1; k < plugCount; ++k)
    if (p.plugName(order[k]) == p.plugName(order[k - 1]))
      return fail(LoadError::BadPlug, "plug '" + std::string(p.plugName(order[k])) +
                                          "' appears twice in the plug table");
  p.plugHashes_ = std::move(hashes);

  // Expression records.
  p.records_.reserve(expressionCount);
  p.plugWritten_.assign(plugCount, 0);
  std::vector<uint32_t> writer(plugCount, kNoPlug); // plug -> expression writing it
  for (uint32_t e = 0; e < expressionCount; ++e) {
    const std::string where = "expression " + std::to_string(e);
    const size_t recordOffset = in.offset();
    if (!in.has(kRecordHeaderSize))
      return fail(LoadError::Truncated, where + ": the record header runs past the end" +
                                            atOffset(recordOffset));
    Record r{};
    r.outputPlug = in.u32();
    r.init = in.f32();
    r.inputCount = in.u16();
    r.constantCount = in.u16();
    r.codeLength = in.u16();
    r.recursionDepth = in.u8();
    r.stackDepth = in.u8();
    if (r.outputPlug >= plugCount)
      return fail(LoadError::BadExpression, where + ": output plug " + std::to_string(r.outputPlug) +
                                                " is not below the plug count " +
                                                std::to_string(plugCount) + atOffset(recordOffset));
    if (r.inputCount > kMaxLeafIndex || r.constantCount > kMaxLeafIndex)
      return fail(LoadError::CountTooLarge,
                  where + ": " + std::to_string(r.inputCount) + " inputs and " +
                      std::to_string(r.constantCount) + " constants exceed the limit of " +
                      std::to_string(kMaxLeafIndex) + atOffset(recordOffset));
    const size_t body = padded(size_t(r.inputCount) * 4 + size_t(r.constantCount) * 4 + r.codeLength);
    if (!in.has(body))
      return fail(LoadError::Truncated, where + ": its inputs, constants and code run past the end" +
                                            atOffset(recordOffset));
    r.inputBegin = static_cast<uint32_t>(p.inputPlugs_.size());
    for (uint32_t k = 0; k < r.inputCount; ++k) {
      const uint32_t plug = in.u32();
      if (plug >= plugCount)
        return fail(LoadError::BadExpression, where + ": input .i[" + std::to_string(k) +
                                                  "] names plug " + std::to_string(plug) +
                                                  ", not below the plug count " +
                                                  std::to_string(plugCount));
      p.inputPlugs_.push_back(plug);
    }
    r.constantBegin = static_cast<uint32_t>(p.constants_.size());
    for (uint32_t k = 0; k < r.constantCount; ++k)
      p.constants_.push_back(in.f32());
    r.codeBegin = static_cast<uint32_t>(p.code_.size());
    auto code = in.take(r.codeLength);
    if (!in.pad())
      return fail(LoadError::BadExpression, where + ": padding after the code is not zero");
    CodeShape shape;
    std::string message;
    if (!checkCode(code, r.constantCount, r.inputCount, shape, message))
      return fail(LoadError::BadCode, where + ": " + message);
    if (shape.recursionDepth != r.recursionDepth || shape.stackDepth != r.stackDepth)
      return fail(LoadError::BadExpression,
                  where + ": declares depths " + std::to_string(r.recursionDepth) + "/" +
                      std::to_string(r.stackDepth) + " but its code needs " +
                      std::to_string(shape.recursionDepth) + "/" + std::to_string(shape.stackDepth));
    p.code_.insert(p.code_.end(), code.begin(), code.end());
    if (writer[r.outputPlug] != kNoPlug)
      return fail(LoadError::DuplicateOutput,
                  where + " writes plug '" + std::string(p.plugName(r.outputPlug)) +
                      "', which expression " + std::to_string(writer[r.outputPlug]) +
                      " writes already");
    writer[r.outputPlug] = e;
    p.plugWritten_[r.outputPlug] = 1;
    p.maxRecursionDepth_ = std::max(p.maxRecursionDepth_, shape.recursionDepth);
    p.maxStackDepth_ = std::max(p.maxStackDepth_, shape.stackDepth);
    p.records_.push_back(r);
  }
  if (in.left() != 0)
    return fail(LoadError::BadHeader, std::to_string(in.left()) +
                                          " bytes follow the last expression" + atOffset(in.offset()));
  if (declaredRecursion != p.maxRecursionDepth_ || declaredStack != p.maxStackDepth_)
    return fail(LoadError::BadHeader, "the header declares depths " +
                                          std::to_string(declaredRecursion) + "/" +
                                          std::to_string(declaredStack) + " but the code needs " +
                                          std::to_string(p.maxRecursionDepth_) + "/" +
                                          std::to_string(p.maxStackDepth_));
  // Dependency order: whatever an expression reads is written, if at all, by
  // an earlier expression (so one pass over the records is a valid schedule).
  for (uint32_t e = 0; e < expressionCount; ++e) {
    const Record &r = p.records_[e];
    for (uint32_t k = 0; k < r.inputCount; ++k) {
      const uint32_t plug = p.inputPlugs_[r.inputBegin + k];
      if (writer[plug] != kNoPlug && writer[plug] >= e)
        return fail(LoadError::NotInDependencyOrder,
                    "expression " + std::to_string(e) + " reads plug '" +
                        std::string(p.plugName(plug)) + "', which expression " +
                        std::to_string(writer[plug]) +
                        (writer[plug] == e ? " (itself) writes" : " writes later"));
    }
  }
  out = std::move(p);
  return {};
}

std::string_view Program::plugName(uint32_t plug) const {
  return std::string_view(names_).substr(nameBegin_[plug], nameLength_[plug]);
}

uint32_t Program::findPlug(std::string_view name) const {
  const uint32_t h = format::fnv1a32(name);
  for (uint32_t i = 0; i < plugCount(); ++i)
    if (plugHashes_[i] == h && plugName(i) == name)
      return i;
  return kNoPlug;
}

ExpressionView Program::expression(uint32_t index) const {
  const Record &r = records_[index];
  ExpressionView v;
  v.outputPlug = r.outputPlug;
  v.init = r.init;
  v.inputPlugs = std::span<const uint32_t>(inputPlugs_).subspan(r.inputBegin, r.inputCount);
  v.constants = std::span<const float>(constants_).subspan(r.constantBegin, r.constantCount);
  v.code = std::span<const uint8_t>(code_).subspan(r.codeBegin, r.codeLength);
  v.recursionDepth = r.recursionDepth;
  v.stackDepth = r.stackDepth;
  return v;
}

void Program::initializeChannels(std::span<float> channels) const {
  for (const Record &r : records_)
    channels[r.outputPlug] = r.init;
}

} // namespace rigc
