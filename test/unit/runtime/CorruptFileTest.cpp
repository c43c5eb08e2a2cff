//===- CorruptFileTest.cpp - the verifier against damaged and hostile files ===//
//
// A valid file with chained expressions, a compare-and-select, a general
// select and wide leaves is cut at every length and has every byte replaced
// by every other value: each result is either refused with an error code and
// a message, or loads and then evaluates on both VMs (under the sanitizer
// build, without any invalid access). Targeted edits check that the right
// error is reported for version, magic, endianness, huge counts, bad plug
// hashes, bad opcodes and dependency order.
//
//===----------------------------------------------------------------------===//
#include "backend/RigFile.h"
#include "rigc/Program.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace rigc;
using namespace rigc::ir;

namespace {

Module sampleRig() {
  Module m;
  {
    Function &f = m.functions.emplace_back();
    f.name = "A_tx";
    for (int k = 0; k < 18; ++k)
      f.inputs.push_back({"In.c" + std::to_string(k)});
    FunctionBuilder b(f);
    ValueId sum = b.input(0);
    for (unsigned k = 1; k < 18; ++k)
      sum = b.op(Op::MAdd, {b.input(k), b.constant(0.25f * float(k)), sum});
    ValueId v = b.op(Op::Select, {b.op(Op::CmpGe, {b.input(0), b.constant(25.0f)}), sum,
                                  b.op(Op::Sin, {b.input(1)})});
    f.outputs.push_back({"A.tx", 1.0f, v});
  }
  {
    Function &f = m.functions.emplace_back();
    f.name = "B_ty";
    f.inputs = {{"A.tx"}, {"In.c3"}};
    FunctionBuilder b(f);
    ValueId v = b.op(Op::Select, {b.op(Op::Or, {b.input(0), b.input(1)}),
                                  b.op(Op::Div, {b.input(0), b.constant(3.0f)}), b.constant(-1.0f)});
    f.outputs.push_back({"B.ty", 0.0f, v});
  }
  return m;
}

std::vector<uint8_t> sampleBytes() {
  SourceManager sm;
  std::ostringstream text;
  DiagnosticEngine diag(sm, text);
  std::vector<uint8_t> out;
  EXPECT_TRUE(backend::writeRigFile(sampleRig(), out, diag)) << text.str();
  return out;
}

LoadStatus tryLoad(const std::vector<uint8_t> &bytes) {
  Program p;
  LoadStatus s = Program::load(bytes, p);
  if (s.ok()) {
    std::vector<float> ch(p.plugCount(), 0.5f);
    p.evaluateRecursive(ch);
    p.evaluateIterative(ch);
  } else {
    EXPECT_FALSE(s.message.empty());
    EXPECT_EQ(p.plugCount(), 0u); // a refused load leaves an empty program
  }
  return s;
}

void put32(std::vector<uint8_t> &b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i)
    b[at + i] = uint8_t(v >> (8 * i));
}

/// Offset of expression `e`'s record (walking the layout of docs/bytecode.md).
size_t recordOffset(const std::vector<uint8_t> &b, unsigned e) {
  auto u32 = [&](size_t at) { return uint32_t(b[at] | b[at + 1] << 8 | b[at + 2] << 16 | b[at + 3] << 24); };
  auto u16 = [&](size_t at) { return uint32_t(b[at] | b[at + 1] << 8); };
  size_t at = format::kHeaderSize + u32(12) * format::kPlugEntrySize + ((u32(20) + 3) & ~3u);
  for (unsigned k = 0; k < e; ++k)
    at += format::kRecordHeaderSize + ((4 * (u16(at + 8) + u16(at + 10)) + u16(at + 12) + 3) & ~3u);
  return at;
}

} // namespace

TEST(CorruptFile, TheSampleIsValid) {
  std::vector<uint8_t> bytes = sampleBytes();
  ASSERT_FALSE(bytes.empty());
  EXPECT_TRUE(tryLoad(bytes).ok());
  EXPECT_EQ(bytes.size() % 4, 0u);
}

TEST(CorruptFile, EveryTruncationIsRefused) {
  std::vector<uint8_t> bytes = sampleBytes();
  for (size_t n = 0; n < bytes.size(); ++n) {
    std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + n);
    LoadStatus s = tryLoad(cut);
    EXPECT_FALSE(s.ok()) << "length " << n;
    EXPECT_EQ(s.error, n < format::kHeaderSize ? LoadError::Truncated : s.error);
  }
  // A trailing byte is refused too.
  bytes.push_back(0);
  EXPECT_FALSE(tryLoad(bytes).ok());
}

TEST(CorruptFile, EverySingleByteChangeIsRefusedOrHarmless) {
  const std::vector<uint8_t> bytes = sampleBytes();
  size_t refused = 0, total = 0;
  for (size_t i = 0; i < bytes.size(); ++i) {
    for (unsigned v = 0; v < 256; ++v) {
      if (v == bytes[i])
        continue;
      std::vector<uint8_t> changed = bytes;
      changed[i] = uint8_t(v);
      refused += !tryLoad(changed).ok();
      ++total;
    }
  }
  // Constants and the init value may take any bits; almost everything else is checked.
  EXPECT_GT(refused, total / 2);
}

TEST(CorruptFile, HeaderErrors) {
  const std::vector<uint8_t> good = sampleBytes();
  auto with = [&](size_t at, uint8_t v) {
    std::vector<uint8_t> b = good;
    b[at] = v;
    return tryLoad(b);
  };
  EXPECT_EQ(with(0, 'X').error, LoadError::BadMagic);
  EXPECT_EQ(with(4, 2).error, LoadError::UnsupportedVersion);
  EXPECT_NE(with(4, 2).message.find("version 2"), std::string::npos);
  EXPECT_EQ(with(5, 1).error, LoadError::UnsupportedVersion); // version 257
  EXPECT_EQ(with(6, 0).error, LoadError::BadEndianness);
  EXPECT_EQ(with(7, 1).error, LoadError::BadHeader);
  EXPECT_EQ(with(24, 60).error, LoadError::BadHeader); // declared max depth
}

TEST(CorruptFile, HugeCountsAreRefusedBeforeAllocating) {
  const std::vector<uint8_t> good = sampleBytes();
  for (size_t field : {12u, 16u, 20u}) { // plug count, expression count, name bytes
    for (uint32_t v : {0xFFFFFFFFu, 1u << 20, 100000u}) {
      std::vector<uint8_t> b = good;
      put32(b, field, v);
      LoadStatus s = tryLoad(b);
      EXPECT_EQ(s.error, LoadError::CountTooLarge) << field << " " << v << ": " << s.message;
    }
  }
  std::vector<uint8_t> b = good;
  put32(b, 8, 0xFFFFFFFFu); // declared file size
  EXPECT_EQ(tryLoad(b).error, LoadError::Truncated);
  // A record claiming 65535 inputs.
  b = good;
  const size_t r = recordOffset(b, 0);
  b[r + 8] = 0xFF;
  b[r + 9] = 0xFF;
  EXPECT_EQ(tryLoad(b).error, LoadError::CountTooLarge);
}

TEST(CorruptFile, PlugAndCodeErrors) {
  const std::vector<uint8_t> good = sampleBytes();
  std::vector<uint8_t> b = good;
  b[format::kHeaderSize] ^= 1; // plug 0's hash
  EXPECT_EQ(tryLoad(b).error, LoadError::BadPlug);
  // Expression 0's first code byte becomes a reserved kind, then a stray wide tail.
  const size_t r = recordOffset(good, 0);
  const size_t code = r + format::kRecordHeaderSize + 4 * (good[r + 8] + good[r + 10]);
  ASSERT_EQ(good[code], 0x32); // select(cmpgte(...)) as the seed's compare-and-select
  for (uint8_t bad : {uint8_t(0xB0), uint8_t(0xF3), uint8_t(0xA1), uint8_t(0x0E), uint8_t(0x36)}) {
    b = good;
    b[code] = bad;
    LoadStatus s = tryLoad(b);
    EXPECT_EQ(s.error, LoadError::BadCode) << int(bad);
    EXPECT_NE(s.message.find("expression 0: code byte 0"), std::string::npos) << s.message;
  }
  // Output plug out of range.
  b = good;
  put32(b, r, 1000);
  EXPECT_EQ(tryLoad(b).error, LoadError::BadExpression);
}

TEST(CorruptFile, DependencyOrderAndDuplicateOutputs) {
  SourceManager sm;
  std::ostringstream text;
  DiagnosticEngine diag(sm, text);
  std::vector<backend::EncodedExpression> records;
  ASSERT_TRUE(backend::encodeRig(sampleRig(), records, diag)) << text.str();
  ASSERT_EQ(records.size(), 2u);
  std::vector<uint8_t> b;
  // Reader before writer.
  std::vector<backend::EncodedExpression> swapped = {records[1], records[0]};
  ASSERT_TRUE(backend::serializeRig(swapped, b, diag));
  LoadStatus s = tryLoad(b);
  EXPECT_EQ(s.error, LoadError::NotInDependencyOrder);
  EXPECT_NE(s.message.find("'A.tx'"), std::string::npos) << s.message;
  // Two writers of one plug.
  std::vector<backend::EncodedExpression> twice = {records[0], records[0]};
  ASSERT_TRUE(backend::serializeRig(twice, b, diag));
  EXPECT_EQ(tryLoad(b).error, LoadError::DuplicateOutput);
  // Reading its own output.
  std::vector<backend::EncodedExpression> self = {records[1]};
  self[0].outputPlug = "A.tx";
  ASSERT_TRUE(backend::serializeRig(self, b, diag));
  EXPECT_EQ(tryLoad(b).error, LoadError::NotInDependencyOrder);
}
