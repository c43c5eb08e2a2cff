//===- RigFile.cpp - the .rigb writer ----------------------------------------===//
//
// Plugs are numbered in bytewise order of their names, so the numbering
// depends only on the set of plugs and matches the generated C++. Every
// multi-byte field is written little-endian byte by byte, whatever the host.
//
//===----------------------------------------------------------------------===//
#include "backend/RigFile.h"

#include "ir/Rig.h"
#include "rigc/Format.h"
#include "rigc/Program.h"

#include <bit>
#include <map>

namespace rigc::backend {

bool encodeRig(const ir::Module &m, std::vector<EncodedExpression> &records,
               DiagnosticEngine &diag) {
  records.clear();
  std::vector<size_t> order;
  if (!ir::orderByDependency(m, order, diag))
    return false;
  bool ok = true;
  for (size_t fi : order) {
    const ir::Function &f = m.functions[fi];
    for (unsigned k = 0; k < f.outputs.size(); ++k) {
      EncodedExpression e;
      std::string error;
      if (!encodeOutput(f, k, e, error)) {
        diag.error(f.loc, error);
        ok = false;
        continue;
      }
      e.outputPlug = outputPlugName(f, k);
      for (unsigned n = 0; n < e.inputPlugs.size(); ++n)
        e.inputPlugs[n] = inputPlugName(f, n);
      records.push_back(std::move(e));
    }
  }
  if (!ok)
    records.clear();
  return ok;
}

namespace {
class Writer {
public:
  explicit Writer(std::vector<uint8_t> &out) : out_(out) {}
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
  void pad() {
    while (out_.size() % 4 != 0)
      u8(0);
  }
  void patch32(size_t at, uint32_t v) {
    for (int s = 0; s < 32; s += 8)
      out_[at + s / 8] = uint8_t(v >> s);
  }

private:
  std::vector<uint8_t> &out_;
};
} // namespace

bool serializeRig(const std::vector<EncodedExpression> &records, std::vector<uint8_t> &out,
                  DiagnosticEngine &diag, RigFileStats *stats) {
  out.clear();
  std::map<std::string, uint32_t> plugIndex; // bytewise order
  for (const EncodedExpression &e : records) {
    for (const std::string &in : e.inputPlugs)
      plugIndex.emplace(in, 0);
    plugIndex.emplace(e.outputPlug, 0);
  }
  std::vector<const std::string *> plugs;
  for (auto &[name, index] : plugIndex) {
    index = uint32_t(plugs.size());
    plugs.push_back(&name);
  }
  if (plugs.size() > format::kMaxPlugs || records.size() > format::kMaxExpressions) {
    diag.error(SourceLoc{}, "the rig has " + std::to_string(plugs.size()) + " plugs and " +
                                std::to_string(records.size()) +
                                " expressions; a .rigb holds at most " +
                                std::to_string(format::kMaxPlugs) + " and " +
                                std::to_string(format::kMaxExpressions));
    return false;
  }
  for (const std::string *name : plugs)
    if (name->empty() || name->size() > format::kMaxNameLength) {
      diag.error(SourceLoc{}, "plug name '" + name->substr(0, 64) + "' is empty or longer than " +
                                  std::to_string(format::kMaxNameLength) + " bytes");
      return false;
    }

  unsigned maxRecursion = 0, maxStack = 0;
  std::vector<format::CodeShape> shapes(records.size());
  for (size_t i = 0; i < records.size(); ++i) {
    const EncodedExpression &e = records[i];
    std::string message;
    if (!format::checkCode(e.code, unsigned(e.constants.size()), unsigned(e.inputPlugs.size()),
                           shapes[i], message)) {
      diag.error(SourceLoc{}, "expression writing '" + e.outputPlug + "': " + message);
      return false;
    }
    maxRecursion = std::max(maxRecursion, shapes[i].recursionDepth);
    maxStack = std::max(maxStack, shapes[i].stackDepth);
  }

  Writer w(out);
  for (uint8_t m : format::kMagic)
    w.u8(m);
  w.u16(format::kVersion);
  w.u8(format::kLittleEndian);
  w.u8(0);
  w.u32(0); // file size, patched at the end
  w.u32(uint32_t(plugs.size()));
  w.u32(uint32_t(records.size()));
  size_t nameBytes = 0;
  for (const std::string *name : plugs)
    nameBytes += name->size();
  w.u32(uint32_t(nameBytes));
  w.u16(uint16_t(maxRecursion));
  w.u16(uint16_t(maxStack));
  w.u32(0);
  uint32_t nameOffset = 0;
  for (const std::string *name : plugs) {
    w.u32(format::fnv1a32(*name));
    w.u32(nameOffset);
    w.u32(uint32_t(name->size()));
    nameOffset += uint32_t(name->size());
  }
  for (const std::string *name : plugs)
    for (char c : *name)
      w.u8(uint8_t(c));
  w.pad();
  RigFileStats s;
  for (size_t i = 0; i < records.size(); ++i) {
    const EncodedExpression &e = records[i];
    w.u32(plugIndex.at(e.outputPlug));
    w.f32(e.init);
    w.u16(uint16_t(e.inputPlugs.size()));
    w.u16(uint16_t(e.constants.size()));
    w.u16(uint16_t(e.code.size()));
    w.u8(uint8_t(shapes[i].recursionDepth));
    w.u8(uint8_t(shapes[i].stackDepth));
    for (const std::string &in : e.inputPlugs)
      w.u32(plugIndex.at(in));
    for (float c : e.constants)
      w.f32(c);
    for (uint8_t b : e.code)
      w.u8(b);
    w.pad();
    s.codeBytes += e.code.size();
    s.maxCodeLength = std::max(s.maxCodeLength, e.code.size());
    s.constants += e.constants.size();
  }
  w.patch32(8, uint32_t(out.size()));
  s.fileBytes = out.size();
  s.plugs = plugs.size();
  s.expressions = records.size();
  if (stats)
    *stats = s;
  return true;
}

bool writeRigFile(const ir::Module &m, std::vector<uint8_t> &out, DiagnosticEngine &diag,
                  RigFileStats *stats) {
  out.clear();
  std::vector<EncodedExpression> records;
  if (!encodeRig(m, records, diag) || !serializeRig(records, out, diag, stats)) {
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
