//===- Program.cpp - the .rigb loader and its verifier ---------------------===//
//
// Reads the version-2 layout of docs/bytecode.md (rigc/Format.h) front to
// back with a bounds-checked cursor, so no field is read before the check
// that it is inside the buffer, and every varint is checked for truncation,
// overlong spelling and overflow. Counts are checked against the fewest bytes
// their entries can take before anything is sized from them, so a huge count
// is refused rather than allocated. What the file leaves out (the hashes of
// stored names, code depths, offsets) is recomputed here. The program is
// built into a fresh object and moved into `out` only when everything passed.
//
//===----------------------------------------------------------------------===//
#include "rigc/Program.h"

#include "rigc/PlugName.h"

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

enum class VarintStatus { Ok, Truncated, Overlong, Overflow };

/// A little-endian reader that never passes the end of its buffer: every
/// fixed-size read is preceded by a has() check, and varint() checks each
/// byte itself.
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
  /// Unsigned LEB128 of a 32-bit value. Refuses a final 0x00 group after the
  /// first byte (overlong: every value has exactly one spelling, so no byte
  /// can change without changing the value) and a fifth byte above 0x0F
  /// (more than 32 bits, or a sixth byte).
  VarintStatus varint(uint32_t &v) {
    uint32_t value = 0;
    for (unsigned i = 0; i < format::kMaxVarintBytes; ++i) {
      if (pos_ >= bytes_.size())
        return VarintStatus::Truncated;
      const uint8_t b = bytes_[pos_++];
      if (i == format::kMaxVarintBytes - 1 && b > 0x0F)
        return VarintStatus::Overflow;
      value |= uint32_t(b & 0x7F) << (7 * i);
      if ((b & 0x80) == 0) {
        if (i > 0 && b == 0)
          return VarintStatus::Overlong;
        v = value;
        return VarintStatus::Ok;
      }
    }
    return VarintStatus::Overflow; // not reached: the fifth byte is <= 0x0F
  }

private:
  std::span<const uint8_t> bytes_;
  size_t pos_ = 0;
};

LoadStatus fail(LoadError e, std::string message) { return LoadStatus{e, std::move(message)}; }

std::string atOffset(size_t off) { return " (at byte " + std::to_string(off) + ")"; }

/// The error for a varint that did not read: truncation is always
/// `truncated`; a malformed one is the section's error `kind`.
LoadStatus varintError(VarintStatus st, LoadError kind, const std::string &what, size_t at) {
  switch (st) {
  case VarintStatus::Truncated:
    return fail(LoadError::Truncated, what + " runs past the end of the file" + atOffset(at));
  case VarintStatus::Overlong:
    return fail(kind, what + " is an overlong varint (a final 0x00 byte)" + atOffset(at));
  default:
    return fail(kind, what + " is a varint of more than 32 bits" + atOffset(at));
  }
}

std::string hex32(uint32_t v) {
  static const char digits[] = "0123456789abcdef";
  std::string s = "0x";
  for (int shift = 28; shift >= 0; shift -= 4)
    s += digits[(v >> shift) & 15];
  return s;
}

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
  const uint8_t flags = in.u8();
  if ((flags & ~kKnownFlags) != 0)
    return fail(LoadError::BadHeader, "header flags " + std::to_string(flags) +
                                          " set bits other than 1 (plug names)" + atOffset(7));
  const bool names = (flags & kFlagPlugNames) != 0;
  uint32_t plugCount = 0, expressionCount = 0;
  size_t at = in.offset();
  if (VarintStatus st = in.varint(plugCount); st != VarintStatus::Ok)
    return varintError(st, LoadError::BadHeader, "the plug count", at);
  at = in.offset();
  if (VarintStatus st = in.varint(expressionCount); st != VarintStatus::Ok)
    return varintError(st, LoadError::BadHeader, "the expression count", at);
  if (plugCount > kMaxPlugs || expressionCount > kMaxExpressions)
    return fail(LoadError::CountTooLarge, std::to_string(plugCount) + " plugs and " +
                                              std::to_string(expressionCount) +
                                              " expressions exceed the limits (" +
                                              std::to_string(kMaxPlugs) + ", " +
                                              std::to_string(kMaxExpressions) + ")");
  // Every entry takes at least its minimum size, so the counts can be
  // checked against the bytes left before any vector is sized from them.
  const uint64_t minimumBytes =
      uint64_t(plugCount) * (names ? kMinNamedPlugSize : kMinHashedPlugSize) +
      uint64_t(expressionCount) * kMinRecordSize;
  if (minimumBytes > in.left())
    return fail(LoadError::CountTooLarge,
                std::to_string(plugCount) + " plugs and " + std::to_string(expressionCount) +
                    " expressions need at least " + std::to_string(minimumBytes) +
                    " bytes, more than the " + std::to_string(in.left()) +
                    " bytes after the header");

  Program p;
  p.hasPlugNames_ = names;
  // Plug table: names (the hash is computed) or hashes alone.
  p.plugHashes_.resize(plugCount);
  if (names) {
    p.nameBegin_.resize(plugCount);
    p.nameLength_.resize(plugCount);
  }
  for (uint32_t i = 0; i < plugCount; ++i) {
    const std::string where = "plug " + std::to_string(i);
    at = in.offset();
    if (!names) {
      if (!in.has(4))
        return fail(LoadError::Truncated, where + ": the hash runs past the end of the file" +
                                              atOffset(at));
      p.plugHashes_[i] = in.u32();
      continue;
    }
    uint32_t length = 0;
    if (VarintStatus st = in.varint(length); st != VarintStatus::Ok)
      return varintError(st, LoadError::BadPlug, where + ": the name length", at);
    if (length == 0 || length > kMaxNameLength)
      return fail(LoadError::BadPlug, where + ": name length " + std::to_string(length) +
                                          " is not 1.." + std::to_string(kMaxNameLength) +
                                          atOffset(at));
    if (!in.has(length))
      return fail(LoadError::Truncated, where + ": its " + std::to_string(length) +
                                            "-byte name runs past the end of the file" +
                                            atOffset(at));
    auto name = in.take(length);
    p.nameBegin_[i] = static_cast<uint32_t>(p.names_.size());
    p.nameLength_[i] = length;
    p.names_.append(name.begin(), name.end());
    p.plugHashes_[i] = fnv1a32(p.plugName(i));
  }
  // Hashes are unique (so names are, and a file without names can still be
  // bound by name): sort indices by hash and compare neighbours.
  p.byHash_.resize(plugCount);
  for (uint32_t i = 0; i < plugCount; ++i)
    p.byHash_[i] = i;
  std::sort(p.byHash_.begin(), p.byHash_.end(), [&](uint32_t a, uint32_t b) {
    return p.plugHashes_[a] != p.plugHashes_[b] ? p.plugHashes_[a] < p.plugHashes_[b] : a < b;
  });
  for (uint32_t k = 1; k < plugCount; ++k) {
    const uint32_t a = p.byHash_[k - 1], b = p.byHash_[k];
    if (p.plugHashes_[a] != p.plugHashes_[b])
      continue;
    if (names && p.plugName(a) == p.plugName(b))
      return fail(LoadError::BadPlug, "plug '" + std::string(p.plugName(a)) +
                                          "' appears twice in the plug table (plugs " +
                                          std::to_string(a) + " and " + std::to_string(b) + ")");
    return fail(LoadError::BadPlug,
                "plugs " + std::to_string(a) + " and " + std::to_string(b) +
                    (names ? " ('" + std::string(p.plugName(a)) + "', '" +
                                 std::string(p.plugName(b)) + "')"
                           : std::string()) +
                    " have the same hash " + hex32(p.plugHashes_[a]));
  }

  // The constant pool: every distinct constant of the rig once, as float32.
  at = in.offset();
  uint32_t poolSize = 0;
  if (VarintStatus st = in.varint(poolSize); st != VarintStatus::Ok)
    return varintError(st, LoadError::BadHeader, "the constant pool size", at);
  if (uint64_t(poolSize) * 4 + uint64_t(expressionCount) * kMinRecordSize > in.left())
    return fail(LoadError::CountTooLarge,
                std::to_string(poolSize) + " pool constants and " +
                    std::to_string(expressionCount) + " expressions need at least " +
                    std::to_string(uint64_t(poolSize) * 4 + uint64_t(expressionCount) * kMinRecordSize) +
                    " bytes, more than the " + std::to_string(in.left()) + " bytes left" +
                    atOffset(at));
  std::vector<float> pool(poolSize);
  for (float &c : pool)
    c = in.f32();

  // Expression records.
  p.records_.reserve(expressionCount);
  p.plugWritten_.assign(plugCount, 0);
  std::vector<uint32_t> writer(plugCount, kNoPlug); // plug -> expression writing it
  for (uint32_t e = 0; e < expressionCount; ++e) {
    const std::string where = "expression " + std::to_string(e);
    const size_t recordOffset = in.offset();
    Record r{};
    uint32_t inputsAndFlag = 0;
    struct Field {
      const char *what;
      uint32_t *value;
    } fields[] = {{"output plug", &r.outputPlug},
                  {"input count", &inputsAndFlag},
                  {"constant count", &r.constantCount},
                  {"code length", &r.codeLength}};
    for (const Field &f : fields) {
      at = in.offset();
      if (VarintStatus st = in.varint(*f.value); st != VarintStatus::Ok)
        return varintError(st, LoadError::BadExpression, where + ": the " + f.what, at);
    }
    r.inputCount = inputsAndFlag >> 1;
    const bool hasInit = (inputsAndFlag & kRecordHasInit) != 0;
    if (r.outputPlug >= plugCount)
      return fail(LoadError::BadExpression, where + ": output plug " + std::to_string(r.outputPlug) +
                                                " is not below the plug count " +
                                                std::to_string(plugCount) + atOffset(recordOffset));
    if (r.inputCount > kMaxLeafIndex || r.constantCount > kMaxLeafIndex ||
        r.codeLength > kMaxCodeLength)
      return fail(LoadError::CountTooLarge,
                  where + ": " + std::to_string(r.inputCount) + " inputs, " +
                      std::to_string(r.constantCount) + " constants and " +
                      std::to_string(r.codeLength) + " code bytes exceed the limits of " +
                      std::to_string(kMaxLeafIndex) + ", " + std::to_string(kMaxLeafIndex) +
                      " and " + std::to_string(kMaxCodeLength) + atOffset(recordOffset));
    // Each input and constant index takes at least one byte, so this is a
    // lower bound checked before the arrays grow.
    const size_t body = (hasInit ? 4 : 0) + size_t(r.inputCount) + size_t(r.constantCount) +
                        r.codeLength;
    if (!in.has(body))
      return fail(LoadError::Truncated, where + ": its init, inputs, constants and code run past "
                                                "the end of the file" + atOffset(recordOffset));
    if (hasInit) {
      at = in.offset();
      r.init = in.f32();
      // +0.0 is spelled by leaving the flag clear; one spelling per file.
      if (std::bit_cast<uint32_t>(r.init) == 0)
        return fail(LoadError::BadExpression,
                    where + ": stores an init value of +0.0, which the format writes by leaving "
                            "the has-init bit clear" + atOffset(at));
    }
    r.inputBegin = static_cast<uint32_t>(p.inputPlugs_.size());
    for (uint32_t k = 0; k < r.inputCount; ++k) {
      uint32_t plug = 0;
      at = in.offset();
      const std::string what = where + ": input .i[" + std::to_string(k) + "]";
      if (VarintStatus st = in.varint(plug); st != VarintStatus::Ok)
        return varintError(st, LoadError::BadExpression, what, at);
      if (plug >= plugCount)
        return fail(LoadError::BadExpression, what + " names plug " + std::to_string(plug) +
                                                  ", not below the plug count " +
                                                  std::to_string(plugCount) + atOffset(at));
      p.inputPlugs_.push_back(plug);
    }
    // Each expression gets its own contiguous copy of the constants it
    // indexes, so ExpressionView::constants stays one span and the VMs index
    // .c[k] directly.
    r.constantBegin = static_cast<uint32_t>(p.constants_.size());
    for (uint32_t k = 0; k < r.constantCount; ++k) {
      uint32_t index = 0;
      at = in.offset();
      const std::string what = where + ": constant .c[" + std::to_string(k) + "]";
      if (VarintStatus st = in.varint(index); st != VarintStatus::Ok)
        return varintError(st, LoadError::BadExpression, what, at);
      if (index >= poolSize)
        return fail(LoadError::BadExpression, what + " is pool entry " + std::to_string(index) +
                                                  ", not below the pool size " +
                                                  std::to_string(poolSize) + atOffset(at));
      p.constants_.push_back(pool[index]);
    }
    // The varints may have taken more than the byte each reckoned above.
    if (!in.has(r.codeLength))
      return fail(LoadError::Truncated, where + ": its code runs past the end of the file" +
                                            atOffset(recordOffset));
    r.codeBegin = static_cast<uint32_t>(p.code_.size());
    const size_t codeOffset = in.offset();
    auto code = in.take(r.codeLength);
    CodeShape shape;
    std::string message;
    if (!checkCode(code, r.constantCount, r.inputCount, shape, message))
      return fail(LoadError::BadCode, where + ": " + message + atOffset(codeOffset));
    r.recursionDepth = static_cast<uint8_t>(shape.recursionDepth);
    r.stackDepth = static_cast<uint8_t>(shape.stackDepth);
    p.code_.insert(p.code_.end(), code.begin(), code.end());
    if (writer[r.outputPlug] != kNoPlug)
      return fail(LoadError::DuplicateOutput,
                  where + " writes plug " + p.describePlug(r.outputPlug) +
                      ", which expression " + std::to_string(writer[r.outputPlug]) +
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
  // Dependency order: whatever an expression reads is written, if at all, by
  // an earlier expression (so one pass over the records is a valid schedule).
  for (uint32_t e = 0; e < expressionCount; ++e) {
    const Record &r = p.records_[e];
    for (uint32_t k = 0; k < r.inputCount; ++k) {
      const uint32_t plug = p.inputPlugs_[r.inputBegin + k];
      if (writer[plug] != kNoPlug && writer[plug] >= e)
        return fail(LoadError::NotInDependencyOrder,
                    "expression " + std::to_string(e) + " reads plug " + p.describePlug(plug) +
                        ", which expression " + std::to_string(writer[plug]) +
                        (writer[plug] == e ? " (itself) writes" : " writes later"));
    }
  }
  out = std::move(p);
  return {};
}

std::string Program::describePlug(uint32_t plug) const {
  if (hasPlugNames_)
    return "'" + std::string(plugName(plug)) + "'";
  return std::to_string(plug) + " (hash " + hex32(plugHashes_[plug]) + ")";
}

std::string_view Program::plugName(uint32_t plug) const {
  if (!hasPlugNames_)
    return {};
  return std::string_view(names_).substr(nameBegin_[plug], nameLength_[plug]);
}

uint32_t Program::findPlugByHash(uint32_t hash) const {
  auto it = std::lower_bound(byHash_.begin(), byHash_.end(), hash,
                             [&](uint32_t plug, uint32_t h) { return plugHashes_[plug] < h; });
  return it != byHash_.end() && plugHashes_[*it] == hash ? *it : kNoPlug;
}

uint32_t Program::findPlug(std::string_view name) const {
  // Hashes are unique within a file, so the hash finds the only candidate;
  // with names stored, the name must match too (another name may share it).
  auto exactly = [&](std::string_view spelling) {
    const uint32_t plug = findPlugByHash(format::fnv1a32(spelling));
    return plug == kNoPlug || (hasPlugNames_ && plugName(plug) != spelling) ? kNoPlug : plug;
  };
  // The compiler writes every plug under its canonical name (rigc/PlugName.h),
  // so `A.tx` is found as `A.translateX`; a file written by other means may
  // hold a name as spelled, which is then found as spelled.
  const std::string canonical = canonicalPlugName(name);
  const uint32_t plug = exactly(canonical);
  return plug == kNoPlug && canonical != name ? exactly(name) : plug;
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
