//===- SlideFormTest.cpp - the slides' compiled forms of examples A, B, C ----===//
//
// Expected strings are the slides' (READING.md); the numbers in the `Number`
// spelling were worked out by hand as the shortest decimals that read back to
// the float32 constants (1/30 -> 0.033333335; 1/-60 -> -0.016666668, where the
// slide, computing in double, prints -0.016666667: both read back to the same
// float32, ours is the nearer).
//
//===----------------------------------------------------------------------===//
#include "backend/SlideForm.h"
#include "SeedExamples.h"

#include <gtest/gtest.h>

using namespace rigc;
using namespace rigc::backend;
using rigc::emittest::seedExampleA;
using rigc::emittest::seedExampleB;
using rigc::emittest::seedExampleC;

namespace {

std::string form(const ir::Function &f, ConstantSpelling spelling) {
  std::string out, error;
  EXPECT_TRUE(slideForm(f, 0, spelling, out, error)) << error;
  return out;
}

std::vector<float> constantsOf(const ir::Function &f) {
  std::vector<TreeNode> nodes;
  std::string error;
  EXPECT_TRUE(unfoldOutputTree(f, 0, nodes, error)) << error;
  return treeConstants(f, nodes);
}

} // namespace

TEST(SlideForm, ExampleA) {
  ir::Function f = seedExampleA();
  EXPECT_EQ(form(f, ConstantSpelling::Table),
            "madd(.i[3], .c[0], madd(.i[2], .c[1], madd(.i[1], .c[2], madd(.i[0], .c[3], .c[4]))))");
  EXPECT_EQ(constantsOf(f),
            (std::vector<float>{1.0f / 20, 1.0f / 50, 1.0f / 30, 1.0f / -30, -12.0f}));
  EXPECT_EQ(form(f, ConstantSpelling::Number),
            "madd(.i[3], 0.05, madd(.i[2], 0.02, madd(.i[1], 0.033333335, "
            "madd(.i[0], -0.033333335, -12))))");
}

TEST(SlideForm, ExampleBSharesConstantsAcrossBranches) {
  ir::Function f = seedExampleB();
  // The branches hold separate constant instructions with equal bits: one
  // table entry each (.c[1] and .c[3] appear in both branches).
  EXPECT_EQ(form(f, ConstantSpelling::Table),
            "select(cmplt(.i[0], .c[0]), madd(.i[2], .c[1], madd(.i[0], .c[2], mul(.i[1], .c[3]))), "
            "madd(.i[2], .c[1], madd(.i[0], .c[4], mul(.i[1], .c[3]))))");
  EXPECT_EQ(constantsOf(f),
            (std::vector<float>{0.0f, 1.0f / -40, 1.0f / -5, 1.0f / -3, 1.0f / 3}));
}

TEST(SlideForm, ExampleCWithNumbersUnfoldsSharedValue) {
  ir::Function f = seedExampleC();
  EXPECT_EQ(form(f, ConstantSpelling::Number),
            "select(cmpgte(.i[0], 25), madd(sub(.i[0], 25), 0.25, mul(.i[1], -0.016666668)), "
            "mul(.i[1], -0.016666668))");
  EXPECT_EQ(form(f, ConstantSpelling::Table),
            "select(cmpgte(.i[0], .c[0]), madd(sub(.i[0], .c[0]), .c[1], mul(.i[1], .c[2])), "
            "mul(.i[1], .c[2]))");
  EXPECT_EQ(constantsOf(f), (std::vector<float>{25.0f, 0.25f, 1.0f / -60}));
}

TEST(SlideForm, ConstantsDedupByBitsNotValue) {
  // 0 and -0 compare equal but are different constants.
  ir::Function f;
  ir::FunctionBuilder b(f);
  ir::ValueId v = b.op(ir::Op::Add, {b.constant(0.0f), b.constant(-0.0f)});
  v = b.op(ir::Op::Mul, {v, b.constant(0.0f)});
  f.outputs = {{"o", 0, v}};
  EXPECT_EQ(form(f, ConstantSpelling::Table), "mul(add(.c[0], .c[1]), .c[0])");
  EXPECT_EQ(form(f, ConstantSpelling::Number), "mul(add(0, -0), 0)");
}

TEST(SlideForm, LeafOutputsAndUnaryOps) {
  ir::Function f;
  f.inputs = {{"a"}};
  ir::FunctionBuilder b(f);
  ir::ValueId in = b.input(0);
  ir::ValueId c = b.constant(2.5f);
  ir::ValueId n = b.op(ir::Op::Neg, {b.op(ir::Op::Abs, {in})});
  f.outputs = {{"x", 0, in}, {"y", 0, c}, {"z", 0, n}};
  std::string out, error;
  ASSERT_TRUE(slideForm(f, 0, ConstantSpelling::Table, out, error));
  EXPECT_EQ(out, ".i[0]");
  ASSERT_TRUE(slideForm(f, 1, ConstantSpelling::Table, out, error));
  EXPECT_EQ(out, ".c[0]");
  ASSERT_TRUE(slideForm(f, 1, ConstantSpelling::Number, out, error));
  EXPECT_EQ(out, "2.5");
  ASSERT_TRUE(slideForm(f, 2, ConstantSpelling::Table, out, error));
  EXPECT_EQ(out, "neg(abs(.i[0]))");
}

TEST(SlideForm, DeepChainDoesNotRecurse) {
  ir::Function f;
  f.inputs = {{"a"}};
  ir::FunctionBuilder b(f);
  ir::ValueId v = b.input(0);
  const int depth = 200000;
  for (int k = 0; k < depth; ++k)
    v = b.op(ir::Op::Neg, {v});
  f.outputs = {{"o", 0, v}};
  std::string out, error;
  ASSERT_TRUE(slideForm(f, 0, ConstantSpelling::Table, out, error)) << error;
  EXPECT_EQ(out.size(), depth * std::string("neg()").size() + std::string(".i[0]").size());
  // depth "neg(" openings, the input, then depth closing parentheses.
  EXPECT_EQ(out.find(".i[0]"), depth * std::string("neg(").size());
  EXPECT_EQ(out.find_first_not_of(')', out.find(".i[0]") + 5), std::string::npos);
}

TEST(SlideForm, RefusesTreesOverTheBudget) {
  // x = add(x, x) forty times: a 41-instruction DAG that unfolds to 2^41 nodes.
  ir::Function f;
  f.name = "blowup";
  f.inputs = {{"a"}};
  ir::FunctionBuilder b(f);
  ir::ValueId v = b.input(0);
  for (int k = 0; k < 40; ++k)
    v = b.op(ir::Op::Add, {v, v});
  f.outputs = {{"o", 0, v}};
  std::string out, error;
  EXPECT_FALSE(slideForm(f, 0, ConstantSpelling::Table, out, error));
  EXPECT_NE(error.find("unfolds to more than"), std::string::npos) << error;
  std::vector<TreeNode> nodes;
  EXPECT_FALSE(unfoldOutputTree(f, 0, nodes, error));
  EXPECT_TRUE(nodes.empty());
  // Four doublings stay within it: 15 adds over 16 inputs.
  ir::Function g;
  g.inputs = {{"a"}};
  ir::FunctionBuilder gb(g);
  ir::ValueId w = gb.input(0);
  for (int k = 0; k < 4; ++k)
    w = gb.op(ir::Op::Add, {w, w});
  g.outputs = {{"o", 0, w}};
  ASSERT_TRUE(unfoldOutputTree(g, 0, nodes, error)) << error;
  EXPECT_EQ(nodes.size(), 31u);  // 15 adds + 16 inputs
  EXPECT_EQ(nodes[0].parent, -1);
  EXPECT_EQ(nodes[1].parent, 0);
}

TEST(SlideForm, RefusesMalformedIR) {
  std::string out, error;
  ir::Function f;
  f.name = "bad";
  ir::FunctionBuilder b(f);
  ir::ValueId c = b.constant(1.0f);
  f.outputs = {{"o", 0, ir::kNoValue}};
  EXPECT_FALSE(slideForm(f, 0, ConstantSpelling::Table, out, error));
  EXPECT_NE(error.find("has no value"), std::string::npos) << error;
  EXPECT_FALSE(slideForm(f, 3, ConstantSpelling::Table, out, error));
  EXPECT_NE(error.find("no output 3"), std::string::npos) << error;

  ir::ValueId self = b.op(ir::Op::Neg, {c});
  f.body[self].operands = {self};  // refers to itself: a cycle
  f.outputs[0].value = self;
  EXPECT_FALSE(slideForm(f, 0, ConstantSpelling::Table, out, error));
  EXPECT_NE(error.find("not defined before it"), std::string::npos) << error;

  f.body[self].operands = {c, c};  // neg with two operands
  EXPECT_FALSE(slideForm(f, 0, ConstantSpelling::Table, out, error));
  EXPECT_NE(error.find("expected 1"), std::string::npos) << error;

  f.body[self].op = static_cast<ir::Op>(250);
  EXPECT_FALSE(slideForm(f, 0, ConstantSpelling::Table, out, error));
  EXPECT_NE(error.find("invalid op"), std::string::npos) << error;
}
