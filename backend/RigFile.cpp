//===- RigFile.cpp - the .rigb writer ----------------------------------------===//
//
// Plugs are numbered in bytewise order of their names, so the numbering
// depends only on the set of plugs and matches the generated C++ (and a file
// without names numbers its plugs as the one with them). Every fixed field is
// written little-endian byte by byte, whatever the host; every count and
// index is a varint in its one canonical spelling (format::appendVarint).
//
//===----------------------------------------------------------------------===//
#include "backend/RigFile.h"

#include "ir/Rig.h"
#include "rigc/Format.h"
#include "rigc/PlugName.h"
#include "rigc/Program.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <map>
#include <span>
#include <tuple>
#include <string_view>
#include <unordered_map>

namespace rigc::backend {

bool encodeRig(const ir::Module &m, std::vector<EncodedExpression> &records,
               DiagnosticEngine &diag) {
  records.clear();
  std::vector<size_t> order;
  return ir::orderByDependency(m, order, diag) && encodeRig(m, order, records, diag);
}

bool encodeRig(const ir::Module &m, const std::vector<size_t> &order,
               std::vector<EncodedExpression> &records, DiagnosticEngine &diag) {
  records.clear();
  bool ok = true;
  for (size_t fi : order) {
    const ir::Function &f = m.functions[fi];
    FunctionEncoder encoder(f);
    std::vector<bool> read(f.inputs.size(), false);
    const size_t first = records.size();
    for (unsigned k = 0; k < f.outputs.size(); ++k) {
      EncodedExpression e;
      std::string error;
      if (!encoder.encode(k, e, error)) {
        diag.error(f.loc, error);
        ok = false;
        continue;
      }
      e.outputPlug = ir::outputPlugName(f, k);
      for (unsigned n = 0; n < e.inputPlugs.size(); ++n) {
        e.inputPlugs[n] = ir::inputPlugName(f, e.inputIndices[n]);
        read[e.inputIndices[n]] = true;
      }
      records.push_back(std::move(e));
    }
    if (records.size() > first)
      for (unsigned n = 0; n < f.inputs.size(); ++n)
        if (!read[n])
          records[first].unreadPlugs.push_back(ir::inputPlugName(f, n));
  }
  if (!ok)
    records.clear();
  return ok;
}

namespace {
/// Appends little-endian fixed fields and varints, byte by byte whatever the host.
class Writer {
public:
  explicit Writer(std::vector<uint8_t> &out) : out_(out) {}
  size_t size() const { return out_.size(); }
  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) {
    u8(uint8_t(v));
    u8(uint8_t(v >> 8));
  }
  void u32(uint32_t v) {
    for (int s = 0; s < 32; s += 8)
      u8(uint8_t(v >> s));
  }
  void f32(float v) { u32(std::bit_cast<uint32_t>(v)); }
  void varint(uint32_t v) { format::appendVarint(out_, v); }

private:
  std::vector<uint8_t> &out_;
};

/// Orders shapes by their counts, then their code bytes.
struct ShapeLess {
  using Key = std::tuple<size_t, size_t, std::span<const uint8_t>>;
  bool operator()(const Key &a, const Key &b) const {
    if (std::get<0>(a) != std::get<0>(b) || std::get<1>(a) != std::get<1>(b))
      return std::pair(std::get<0>(a), std::get<1>(a)) < std::pair(std::get<0>(b), std::get<1>(b));
    const auto &x = std::get<2>(a), &y = std::get<2>(b);
    return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end());
  }
};

std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}
} // namespace

bool serializeRig(const std::vector<EncodedExpression> &records, std::vector<uint8_t> &out,
                  DiagnosticEngine &diag, RigFileStats *stats, const RigFileOptions &options) {
  out.clear();
  // The distinct plug names in bytewise order (string_view compares bytes as
  // unsigned, as std::string does), then a hash map from name to number.
  std::vector<std::string_view> plugs;
  for (const EncodedExpression &e : records) {
    for (const std::string &in : e.inputPlugs)
      plugs.push_back(in);
    for (const std::string &in : e.unreadPlugs)
      plugs.push_back(in);
    plugs.push_back(e.outputPlug);
  }
  std::sort(plugs.begin(), plugs.end());
  plugs.erase(std::unique(plugs.begin(), plugs.end()), plugs.end());
  std::unordered_map<std::string_view, uint32_t> plugIndex;
  plugIndex.reserve(plugs.size());
  for (uint32_t i = 0; i < plugs.size(); ++i)
    plugIndex.emplace(plugs[i], i);
  if (plugs.size() > format::kMaxPlugs || records.size() > format::kMaxExpressions) {
    diag.error(SourceLoc{}, "the rig has " + std::to_string(plugs.size()) + " plugs and " +
                                std::to_string(records.size()) +
                                " expressions; a .rigb holds at most " +
                                std::to_string(format::kMaxPlugs) + " and " +
                                std::to_string(format::kMaxExpressions));
    return false;
  }
  // The loader refuses any other name; the readers check names where they
  // enter, so this is for modules built another way (IR text, code).
  for (std::string_view name : plugs) {
    size_t offset = 0;
    std::string why;
    if (!checkPlugName(name, offset, why)) {
      diag.error(SourceLoc{}, why);
      return false;
    }
  }
  // The runtime binds a file without names by hash, and refuses two plugs
  // with one hash in any file, so a collision is an error whatever the option.
  std::unordered_map<uint32_t, std::string_view> byHash;
  byHash.reserve(plugs.size());
  for (std::string_view name : plugs) {
    const uint32_t h = format::fnv1a32(name);
    auto [it, inserted] = byHash.emplace(h, name);
    if (!inserted) {
      diag.error(SourceLoc{}, "plugs '" + std::string(it->second) + "' and '" + std::string(name) +
                                  "' have the same FNV-1a hash " + hex32(h) +
                                  "; a .rigb identifies plugs by hash, so rename one of them");
      return false;
    }
  }

  // Room for the whole file, so the byte-by-byte writes never regrow it.
  size_t estimate = 64 + 4 * plugs.size();
  for (std::string_view name : plugs)
    estimate += name.size() + 1;
  for (const EncodedExpression &e : records)
    estimate += 16 + 2 * (e.inputPlugs.size() + e.constants.size()) + e.code.size();
  out.reserve(estimate);

  RigFileStats s;
  Writer w(out);
  for (uint8_t m : format::kMagic)
    w.u8(m);
  w.u16(format::kVersion);
  w.u8(format::kLittleEndian);
  w.u8(options.plugNames ? format::kFlagPlugNames : 0);
  w.u32(0); // the file size and
  w.u32(0); // the checksum, both set once the file is complete
  w.u8(format::kConvention.angle);
  w.u8(format::kConvention.distance);
  w.u8(format::kConvention.time);
  w.u8(format::kConvention.plugNames);
  w.varint(uint32_t(plugs.size()));
  w.varint(uint32_t(records.size()));
  s.headerBytes = w.size();
  for (std::string_view name : plugs) {
    if (!options.plugNames) {
      w.u32(format::fnv1a32(name));
      s.plugTableBytes += 4;
      continue;
    }
    w.varint(uint32_t(name.size()));
    s.plugTableBytes += format::varintSize(uint32_t(name.size()));
    for (char c : name)
      w.u8(uint8_t(c));
    s.nameBytes += name.size();
  }
  // The constant pool: each distinct bit pattern once, the most used first
  // (ties in order of first use), so the common constants get one-byte
  // indices. The numbering depends only on the records, never on the host.
  struct PoolEntry {
    uint32_t bits;
    size_t count, firstUse;
  };
  std::vector<PoolEntry> entries;
  std::unordered_map<uint32_t, uint32_t> poolIndex; // bits -> entry, then -> pool index
  size_t use = 0;
  for (const EncodedExpression &e : records)
    for (float c : e.constants) {
      const uint32_t bits = std::bit_cast<uint32_t>(c);
      auto [it, inserted] = poolIndex.emplace(bits, uint32_t(entries.size()));
      if (inserted)
        entries.push_back({bits, 0, use});
      ++entries[it->second].count;
      ++use;
    }
  // A total order (first uses differ), so no tie depends on the sort.
  std::sort(entries.begin(), entries.end(), [](const PoolEntry &a, const PoolEntry &b) {
    return a.count != b.count ? a.count > b.count : a.firstUse < b.firstUse;
  });
  std::vector<uint32_t> pool;
  pool.reserve(entries.size());
  for (const PoolEntry &entry : entries) {
    poolIndex[entry.bits] = uint32_t(pool.size());
    pool.push_back(entry.bits);
  }
  w.varint(uint32_t(pool.size()));
  for (uint32_t bits : pool)
    w.u32(bits);
  s.constantBytes = format::varintSize(uint32_t(pool.size())) + 4 * pool.size();

  // The shapes: each distinct (inputs, constants, code) once, the most used
  // first (ties in order of first use), as the pool is ordered.
  std::vector<uint32_t> shapeOf(records.size());
  {
    struct ShapeEntry {
      size_t record, count;
    };
    std::vector<ShapeEntry> shapes;
    std::map<std::tuple<size_t, size_t, std::span<const uint8_t>>, uint32_t, ShapeLess> shapeIndex;
    for (size_t r = 0; r < records.size(); ++r) {
      const EncodedExpression &e = records[r];
      auto [it, inserted] = shapeIndex.emplace(
          std::tuple{e.inputPlugs.size(), e.constants.size(), std::span<const uint8_t>(e.code)},
          uint32_t(shapes.size()));
      if (inserted)
        shapes.push_back({r, 0});
      ++shapes[it->second].count;
      shapeOf[r] = it->second;
    }
    std::vector<uint32_t> order(shapes.size()), rank(shapes.size());
    for (uint32_t k = 0; k < order.size(); ++k)
      order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return shapes[a].count > shapes[b].count; });
    for (uint32_t k = 0; k < order.size(); ++k)
      rank[order[k]] = k;
    for (uint32_t &k : shapeOf)
      k = rank[k];
    const size_t start = w.size();
    w.varint(uint32_t(shapes.size()));
    for (uint32_t k : order) {
      const EncodedExpression &e = records[shapes[k].record];
      w.varint(uint32_t(e.inputPlugs.size()));
      w.varint(uint32_t(e.constants.size()));
      for (uint8_t b : e.code)
        w.u8(b);
      s.storedCodeBytes += e.code.size();
    }
    s.shapes = shapes.size();
    s.shapeBytes = w.size() - start;
  }

  for (size_t r = 0; r < records.size(); ++r) {
    const EncodedExpression &e = records[r];
    size_t start = w.size();
    // +0.0 (bits 0, the usual init) is the absent init; -0.0 is stored.
    const bool hasInit = std::bit_cast<uint32_t>(e.init) != 0;
    w.varint(plugIndex.at(e.outputPlug));
    w.varint(shapeOf[r] << 1 | (hasInit ? format::kRecordHasInit : 0));
    if (hasInit)
      w.f32(e.init);
    s.recordBytes += w.size() - start;
    start = w.size();
    for (const std::string &in : e.inputPlugs)
      w.varint(plugIndex.at(in));
    s.inputBytes += w.size() - start;
    start = w.size();
    for (float c : e.constants)
      w.varint(poolIndex.at(std::bit_cast<uint32_t>(c)));
    s.constantIndexBytes += w.size() - start;
    s.codeBytes += e.code.size();
    s.maxCodeLength = std::max(s.maxCodeLength, e.code.size());
    s.constants += e.constants.size();
  }
  if (out.size() > UINT32_MAX) {
    diag.error(SourceLoc{}, "the rig's .rigb would take " + std::to_string(out.size()) +
                                " bytes; its u32 size field allows at most 4294967295");
    out.clear();
    return false;
  }
  format::sealFile(out, format::kFileSizeOffset, format::kChecksumOffset);
  s.fileBytes = out.size();
  s.plugs = plugs.size();
  s.expressions = records.size();
  if (stats)
    *stats = s;
  return true;
}

bool writeRigFile(const ir::Module &m, std::vector<uint8_t> &out, DiagnosticEngine &diag,
                  RigFileStats *stats, const RigFileOptions &options) {
  out.clear();
  std::vector<size_t> order;
  return ir::orderByDependency(m, order, diag) && writeRigFile(m, order, out, diag, stats, options);
}

bool writeRigFile(const ir::Module &m, const std::vector<size_t> &order, std::vector<uint8_t> &out,
                  DiagnosticEngine &diag, RigFileStats *stats, const RigFileOptions &options) {
  out.clear();
  std::vector<EncodedExpression> records;
  if (!encodeRig(m, order, records, diag) || !serializeRig(records, out, diag, stats, options)) {
    out.clear();
    return false;
  }
  Program check;
  LoadStatus status = Program::load(out, check);
  if (!status.ok()) {
    diag.error(SourceLoc{}, std::string("internal error: the runtime refuses the written file (") +
                                loadErrorName(status.error) + "): " + status.message);
    out.clear();
    return false;
  }
  return true;
}

} // namespace rigc::backend
