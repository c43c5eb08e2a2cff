//===- BytecodeTest.cpp - the seed's encoding, golden and extended -----------===//
//
// The golden bytes are the seed talk's slide "Example Output" as decoded in
// ../shared/seed/READING.md; the IR trees are built by hand in the shapes the
// slides print, so these tests pin the encoder, not the optimizer. Where the
// -O1 pipeline is available the same expressions are also compiled from
// their source text.
//
//===----------------------------------------------------------------------===//
#include "backend/Bytecode.h"
#include "backend/Disassembler.h"
#include "backend/RigFile.h"
#include "frontend/Frontend.h"
#include "rigc/Program.h"

#include <cstdio>
#include <set>
#include "ir/IR.h"
#include "passes/PassManager.h"
#include "rigc/Format.h"

#include <gtest/gtest.h>

#include <bit>
#include <sstream>

using namespace rigc;
using namespace rigc::ir;
using backend::EncodedExpression;

namespace {

std::vector<uint8_t> bytes(std::initializer_list<int> list) {
  std::vector<uint8_t> out;
  for (int b : list)
    out.push_back(uint8_t(b));
  return out;
}

Function seedA() {
  // madd(.i[3], .c[0], madd(.i[2], .c[1], madd(.i[1], .c[2], madd(.i[0], .c[3], .c[4]))))
  // built innermost first, so the body's constant order (-12 first) differs
  // from the prefix order the table must follow.
  Function f;
  f.name = "A";
  f.inputs.resize(4);
  FunctionBuilder b(f);
  ValueId m0 = b.op(Op::MAdd, {b.input(0), b.constant(1.0f / -30.0f), b.constant(-12.0f)});
  ValueId m1 = b.op(Op::MAdd, {b.input(1), b.constant(1.0f / 30.0f), m0});
  ValueId m2 = b.op(Op::MAdd, {b.input(2), b.constant(1.0f / 50.0f), m1});
  ValueId m3 = b.op(Op::MAdd, {b.input(3), b.constant(1.0f / 20.0f), m2});
  f.outputs.push_back({"", 0.0f, m3});
  return f;
}

Function seedB() {
  // select(cmplt(.i[0], .c[0]), madd(.i[2], .c[1], madd(.i[0], .c[2], mul(.i[1], .c[3]))),
  //                             madd(.i[2], .c[1], madd(.i[0], .c[4], mul(.i[1], .c[3]))))
  Function f;
  f.name = "B";
  f.inputs.resize(3);
  FunctionBuilder b(f);
  ValueId i0 = b.input(0), i1 = b.input(1), i2 = b.input(2);
  ValueId third = b.constant(1.0f / -3.0f), fortieth = b.constant(1.0f / -40.0f);
  ValueId thenV = b.op(Op::MAdd, {i2, fortieth,
                                  b.op(Op::MAdd, {i0, b.constant(1.0f / -5.0f),
                                                  b.op(Op::Mul, {i1, third})})});
  ValueId elseV = b.op(Op::MAdd, {i2, fortieth,
                                  b.op(Op::MAdd, {i0, b.constant(1.0f / 3.0f),
                                                  b.op(Op::Mul, {i1, third})})});
  ValueId cond = b.op(Op::CmpLt, {i0, b.constant(0.0f)});
  f.outputs.push_back({"", 0.0f, b.op(Op::Select, {cond, thenV, elseV})});
  return f;
}

EncodedExpression encode(const Function &f, unsigned output = 0) {
  EncodedExpression e;
  std::string error;
  EXPECT_TRUE(backend::encodeOutput(f, output, e, error)) << error;
  return e;
}

std::vector<uint32_t> bitsOf(const std::vector<float> &v) {
  std::vector<uint32_t> out;
  for (float x : v)
    out.push_back(std::bit_cast<uint32_t>(x));
  return out;
}

/// Compiles internal-form text at -O`level`; false when the pipeline is missing or fails.
bool compileOptimized(const std::string &text, int level, Module &m) {
  std::string errors;
  if (!frontend::compileInternalText(text, m, &errors)) {
    ADD_FAILURE() << errors;
    return false;
  }
  passes::PassManager pm;
  std::string error;
  if (!pm.addPasses(passes::pipelineForLevel(level, false), error)) {
    ADD_FAILURE() << error;
    return false;
  }
  SourceManager sm;
  std::ostringstream diagText, dumps;
  DiagnosticEngine diag(sm, diagText);
  if (!pm.run(m, diag, dumps)) {
    ADD_FAILURE() << diagText.str();
    return false;
  }
  return true;
}

const char *kSourceA = "if (.I[0]<0){.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}"
                       "else{.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}";
const char *kSourceB = "if (.I[0]<0){.O[0] =(.I[0]/-5)+(.I[1]/-3)+(.I[2]/-40);}"
                       "else{.O[0] =(.I[0]/3)+(.I[1]/-3)+(.I[2]/-40);}";

} // namespace

TEST(BytecodeGolden, SeedExampleA) {
  EncodedExpression e = encode(seedA());
  EXPECT_EQ(e.code, bytes({4, 35, 16, 4, 34, 17, 4, 33, 18, 4, 32, 19, 20}));
  EXPECT_EQ(bitsOf(e.constants),
            bitsOf({1.0f / 20.0f, 1.0f / 50.0f, 1.0f / 30.0f, 1.0f / -30.0f, -12.0f}));
  EXPECT_NEAR(e.constants[2], 0.0333333f, 1e-7f);
  EXPECT_NEAR(e.constants[3], -0.0333333f, 1e-7f);
}

TEST(BytecodeGolden, SeedExampleB) {
  EncodedExpression e = encode(seedB());
  EXPECT_EQ(e.code, bytes({51, 32, 16, 4, 34, 17, 4, 32, 18, 2, 33, 19, 4, 34, 17, 4, 32, 20, 2,
                           33, 19}));
  EXPECT_EQ(bitsOf(e.constants),
            bitsOf({0.0f, 1.0f / -40.0f, 1.0f / -5.0f, 1.0f / -3.0f, 1.0f / 3.0f}));
}

TEST(BytecodeGolden, SeedExamplesFromSourceAtO1) {
  Module a, b;
  ASSERT_TRUE(compileOptimized(kSourceA, 1, a));
  ASSERT_TRUE(compileOptimized(kSourceB, 1, b));
  EncodedExpression ea = encode(a.functions[0]), eb = encode(b.functions[0]);
  EXPECT_EQ(ea.code, bytes({4, 35, 16, 4, 34, 17, 4, 33, 18, 4, 32, 19, 20}));
  EXPECT_EQ(eb.code, bytes({51, 32, 16, 4, 34, 17, 4, 32, 18, 2, 33, 19, 4, 34, 17, 4, 32, 20, 2,
                            33, 19}));
  ASSERT_EQ(ea.constants.size(), 5u);
  EXPECT_FLOAT_EQ(ea.constants[0], 0.05f);
  EXPECT_FLOAT_EQ(ea.constants[4], -12.0f);
  ASSERT_EQ(eb.constants.size(), 5u);
  EXPECT_FLOAT_EQ(eb.constants[3], -1.0f / 3.0f);
}

TEST(BytecodeGolden, SlideFormOfTheSeedCode) {
  EXPECT_EQ(backend::slideFormOfCode(encode(seedA()).code),
            "madd(.i[3], .c[0], madd(.i[2], .c[1], madd(.i[1], .c[2], madd(.i[0], .c[3], .c[4]))))");
  EXPECT_EQ(backend::slideFormOfCode(encode(seedB()).code),
            "select(cmplt(.i[0], .c[0]), madd(.i[2], .c[1], madd(.i[0], .c[2], mul(.i[1], .c[3]))), "
            "madd(.i[2], .c[1], madd(.i[0], .c[4], mul(.i[1], .c[3]))))");
}

TEST(BytecodeExtensions, GeneralSelectComparisonValueAndNe) {
  Function f;
  f.inputs.resize(2);
  FunctionBuilder b(f);
  ValueId i0 = b.input(0), i1 = b.input(1);
  // select(and(i0, i1), cmpgt(i0, i1), neg(i1)): 0x0D 0x0A 0x20 0x21 0x41 0x20 0x21 0x07 0x21
  ValueId s = b.op(Op::Select, {b.op(Op::And, {i0, i1}), b.op(Op::CmpGt, {i0, i1}),
                                b.op(Op::Neg, {i1})});
  // select(cmpne(i0, 1), i0, i1) -> compare-and-select with the ne extension 0x35.
  ValueId ne = b.op(Op::Select, {b.op(Op::CmpNe, {i0, b.constant(1.0f)}), i0, i1});
  f.outputs.push_back({"", 0, s});
  f.outputs.push_back({"", 0, ne});
  EXPECT_EQ(encode(f, 0).code, bytes({0x0D, 0x0A, 0x20, 0x21, 0x41, 0x20, 0x21, 0x07, 0x21}));
  EXPECT_EQ(encode(f, 1).code, bytes({0x35, 0x20, 0x10, 0x20, 0x21}));
}

TEST(BytecodeExtensions, EveryIrOperationHasAByte) {
  for (unsigned k = 0; k < kNumOps; ++k) {
    const Op op = Op(k);
    if (op == Op::Const || op == Op::Input)
      continue;
    Function f;
    f.name = mnemonic(op);
    f.inputs.resize(arity(op));
    FunctionBuilder b(f);
    std::vector<ValueId> operands;
    for (unsigned i = 0; i < arity(op); ++i)
      operands.push_back(b.input(i));
    f.outputs.push_back({"", 0, b.op(op, operands)});
    EncodedExpression e = encode(f);
    ASSERT_EQ(e.code.size(), 1 + arity(op)) << mnemonic(op);
    const format::NodeInfo &info = format::nodeInfo(e.code[0]);
    EXPECT_EQ(info.arity, arity(op)) << mnemonic(op);
    EXPECT_STREQ(info.mnemonic, mnemonic(op));
  }
}

TEST(BytecodeExtensions, WideConstantsAndInputsBeyondSixteen) {
  // sum of .I[k] * (k + 0.5) for k < 20: 20 inputs, 20 distinct constants.
  Function f;
  f.inputs.resize(20);
  FunctionBuilder b(f);
  ValueId sum = b.op(Op::Mul, {b.input(0), b.constant(0.5f)});
  for (unsigned k = 1; k < 20; ++k)
    sum = b.op(Op::MAdd, {b.input(k), b.constant(k + 0.5f), sum});
  f.outputs.push_back({"", 0, sum});
  EncodedExpression e = encode(f);
  ASSERT_EQ(e.constants.size(), 20u);
  // Prefix order: madd(.i[19], .c[0], madd(.i[18], .c[1], ...)); .i[19] and
  // .c[0] come first: wide input 19 = 0x91 0xA3, then constant 0 = 0x10.
  EXPECT_EQ(e.code[0], 0x04);
  EXPECT_EQ(e.code[1], 0x91);
  EXPECT_EQ(e.code[2], 0xA3);
  EXPECT_EQ(e.code[3], 0x10);
  EXPECT_FLOAT_EQ(e.constants[0], 19.5f);
  // The innermost mul(.i[0], .c[19]) ends the code: 0x02 0x20 0x81 0xA3.
  const size_t n = e.code.size();
  EXPECT_EQ(bytes({e.code[n - 4], e.code[n - 3], e.code[n - 2], e.code[n - 1]}),
            bytes({0x02, 0x20, 0x81, 0xA3}));
}

TEST(BytecodeLimits, DepthLimitIsEnforcedExactly) {
  for (unsigned depth : {format::kMaxDepth, format::kMaxDepth + 1}) {
    // neg(neg(...neg(.i[0]))): depth-1 negations over one leaf.
    Function f;
    f.name = "deep";
    f.inputs.resize(1);
    FunctionBuilder b(f);
    ValueId v = b.input(0);
    for (unsigned k = 1; k < depth; ++k)
      v = b.op(Op::Neg, {v});
    f.outputs.push_back({"", 0, v});
    EncodedExpression e;
    std::string error;
    bool ok = backend::encodeOutput(f, 0, e, error);
    EXPECT_EQ(ok, depth <= format::kMaxDepth) << depth;
    if (!ok)
      EXPECT_NE(error.find("nests 65 deep"), std::string::npos) << error;
  }
}

TEST(BytecodeLimits, SharedValuesUnfoldButAHugeTreeIsRefusedQuickly) {
  // x1 = x0*x0, x2 = x1*x1, ...: 40 levels unfold to 2^41 nodes.
  Function f;
  f.name = "dag";
  f.inputs.resize(1);
  FunctionBuilder b(f);
  ValueId v = b.input(0);
  for (int k = 0; k < 40; ++k)
    v = b.op(Op::Mul, {v, v});
  f.outputs.push_back({"", 0, v});
  EncodedExpression e;
  std::string error;
  EXPECT_FALSE(backend::encodeOutput(f, 0, e, error));
  EXPECT_NE(error.find("nodes"), std::string::npos) << error;
  // Three levels unfold to 15 nodes: mul(mul(mul(i,i),mul(i,i)),mul(...)).
  Function g;
  g.inputs.resize(1);
  FunctionBuilder gb(g);
  ValueId w = gb.input(0);
  for (int k = 0; k < 3; ++k)
    w = gb.op(Op::Mul, {w, w});
  g.outputs.push_back({"", 0, w});
  EXPECT_EQ(encode(g).code, bytes({2, 2, 2, 32, 32, 2, 32, 32, 2, 2, 32, 32, 2, 32, 32}));
}

TEST(BytecodeLimits, ConstantTableLimit) {
  // A balanced sum of `count` terms .c[k] * .I[0]: shallow, so only the
  // constant table can overflow.
  for (int count : {256, 257}) {
    Function f;
    f.name = "many";
    f.inputs.resize(1);
    FunctionBuilder b(f);
    std::vector<ValueId> terms;
    for (int k = 0; k < count; ++k)
      terms.push_back(b.op(Op::Mul, {b.constant(float(k) + 0.25f), b.input(0)}));
    while (terms.size() > 1) {
      std::vector<ValueId> next;
      for (size_t i = 0; i + 1 < terms.size(); i += 2)
        next.push_back(b.op(Op::Add, {terms[i], terms[i + 1]}));
      if (terms.size() % 2)
        next.push_back(terms.back());
      terms = next;
    }
    f.outputs.push_back({"", 0, terms[0]});
    EncodedExpression e;
    std::string error;
    bool ok = backend::encodeOutput(f, 0, e, error);
    EXPECT_EQ(ok, count <= 256) << count;
    if (ok)
      EXPECT_EQ(e.constants.size(), 256u);
    else
      EXPECT_NE(error.find("constant 256"), std::string::npos) << error;
  }
}

TEST(BytecodeLimits, MissingOutputIsAnError) {
  Function f = seedA();
  EncodedExpression e;
  std::string error;
  EXPECT_FALSE(backend::encodeOutput(f, 1, e, error));
  EXPECT_NE(error.find("no output 1"), std::string::npos);
}

namespace {
/// The examples rig (examples/seed-rig.xml) at -O`level` as a .rigb. With
/// `copies` > 36 the rig is repeated (helper plugs renamed per copy,
/// skeleton plugs shared) up to that many expressions.
std::vector<uint8_t> seedRigFile(int level, backend::RigFileStats *stats = nullptr,
                                 size_t copies = 0) {
  SourceManager sm;
  std::ostringstream diagText;
  DiagnosticEngine diag(sm, diagText);
  std::vector<ast::Expression> expressions;
  EXPECT_TRUE(frontend::readFile(RIGC_SOURCE_DIR "/examples/seed-rig.xml", sm, diag, expressions))
      << diagText.str();
  Module m;
  for (const ast::Expression &e : expressions) {
    Function f;
    EXPECT_TRUE(frontend::lowerToIR(e, diag, f)) << diagText.str();
    f.name = "e" + std::to_string(m.functions.size());
    m.functions.push_back(std::move(f));
  }
  if (copies > m.functions.size()) {
    std::set<std::string> helpers;
    for (const Function &f : m.functions)
      for (const OutputDecl &o : f.outputs)
        helpers.insert(o.plug);
    const Module seed = m;
    for (size_t copy = 1; m.functions.size() < copies; ++copy) {
      for (size_t k = 0; k < seed.functions.size() && m.functions.size() < copies; ++k) {
        Function f = seed.functions[k];
        const std::string suffix = "_" + std::to_string(copy);
        f.name += suffix;
        for (OutputDecl &o : f.outputs)
          o.plug += suffix;
        for (InputDecl &in : f.inputs)
          if (helpers.count(in.plug))
            in.plug += suffix;
        m.functions.push_back(std::move(f));
      }
    }
  }
  passes::PassManager pm;
  std::string error;
  EXPECT_TRUE(pm.addPasses(passes::pipelineForLevel(level, false), error)) << error;
  std::ostringstream dumps;
  EXPECT_TRUE(pm.run(m, diag, dumps)) << diagText.str();
  std::vector<uint8_t> out;
  EXPECT_TRUE(backend::writeRigFile(m, out, diag, stats)) << diagText.str();
  return out;
}
} // namespace

TEST(Disassembler, SeedRigShowsTheSlidesBytes) {
  std::string text;
  LoadStatus status;
  ASSERT_TRUE(backend::disassemble(seedRigFile(1), text, status)) << status.message;
  // Expression A (first in the file, nothing drives it): four madds, 13 bytes.
  EXPECT_NE(text.find("expr 0: RightShoulderTop_AUTO.translateX init -12 inputs (RightShoulder.rotateY, "
                      "RightShoulder.rotateZ, RightArm.rotateY, RightArm.rotateZ) constants (0.05, "
                      "0.02, 0.033333335, -0.033333335, -12) code 13 depth 5 stack 3\n"
                      "  bytes: 4, 35, 16, 4, 34, 17, 4, 33, 18, 4, 32, 19, 20\n"
                      "  tree: madd(.i[3], .c[0], madd(.i[2], .c[1], madd(.i[1], .c[2], "
                      "madd(.i[0], .c[3], .c[4]))))\n"
                      "  0000  04     madd\n"
                      "  0001  23       .i[3]  RightArm.rotateZ\n"
                      "  0002  10       .c[0]  0.05\n"
                      "  0003  04       madd\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("expr 1: RightShoulderTop_AUTO.translateZ init 0 inputs (RightShoulder.rotateY, "
                      "RightShoulder.rotateZ, RightArm.rotateY) constants (0, -0.025, -0.2, "
                      "-0.33333334, 0.33333334) code 21 depth 5 stack 4\n"
                      "  bytes: 51, 32, 16, 4, 34, 17, 4, 32, 18, 2, 33, 19, 4, 34, 17, 4, 32, 20, "
                      "2, 33, 19\n"
                      "  tree: select(cmplt(.i[0], .c[0]), "),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  0000  33     select.cmplt\n"), std::string::npos);
}

TEST(Disassembler, RefusedFileGivesTheVerifierError) {
  std::vector<uint8_t> bytes = seedRigFile(1);
  bytes[4] = 9;
  std::string text;
  LoadStatus status;
  EXPECT_FALSE(backend::disassemble(bytes, text, status));
  EXPECT_EQ(status.error, LoadError::UnsupportedVersion);
  EXPECT_TRUE(text.empty());
}

TEST(RigFile, SizesOfTheSeedRig) {
  backend::RigFileStats o0, o1, o2;
  std::vector<uint8_t> b0 = seedRigFile(0, &o0), b1 = seedRigFile(1, &o1), b2 = seedRigFile(2, &o2);
  EXPECT_EQ(o1.fileBytes, b1.size());
  EXPECT_EQ(b1.size() % 4, 0u);
  EXPECT_EQ(o0.expressions, o1.expressions);
  // Fusion and constant folding only shrink the code.
  EXPECT_LT(o1.codeBytes, o0.codeBytes);
  EXPECT_LE(o2.codeBytes, o1.codeBytes);
  std::printf("seed rig: %zu expressions, %zu plugs; code bytes avg/max -O0 %.2f/%zu, "
              "-O1 %.2f/%zu, -O2 %.2f/%zu; file bytes %zu/%zu/%zu\n",
              o1.expressions, o1.plugs, o0.averageCodeLength(), o0.maxCodeLength,
              o1.averageCodeLength(), o1.maxCodeLength, o2.averageCodeLength(), o2.maxCodeLength,
              o0.fileBytes, o1.fileBytes, o2.fileBytes);
  // The talk's average character has 134 expressions.
  backend::RigFileStats big;
  std::vector<uint8_t> b134 = seedRigFile(1, &big, 134);
  EXPECT_EQ(big.expressions, 134u);
  Program p;
  EXPECT_TRUE(Program::load(b134, p).ok());
  std::printf("134-expression rig at -O1: %zu bytes, %zu plugs, code avg %.2f max %zu\n",
              big.fileBytes, big.plugs, big.averageCodeLength(), big.maxCodeLength);
}

TEST(Disassembler, SeedExampleCBranching) {
  // The slide "Branching": select(cmpgte(.i[0], 25), madd(sub(.i[0], 25), 0.25,
  // mul(.i[1], -1/60)), mul(.i[1], -1/60)): 0x32 .i0 .c0 madd sub .i0 .c0 .c1 mul .i1 .c2 mul .i1 .c2.
  std::string text;
  LoadStatus status;
  ASSERT_TRUE(backend::disassemble(seedRigFile(1), text, status)) << status.message;
  EXPECT_NE(text.find(": RightElbow_AUTO.translateY init 0 inputs (RightForeArm.rotateZ, "
                      "RightForeArm.rotateY) constants (25, 0.25, -0.016666668) code 14 depth 4 stack 5\n"
                      "  bytes: 50, 32, 16, 4, 1, 32, 16, 17, 2, 33, 18, 2, 33, 18\n"),
            std::string::npos)
      << text;
}
