//===- LowerTest.cpp - if-conversion, MEL int typing, seed expressions ------===//
//
// Expected values are worked out by hand from the expression text (MEL rules:
// int op int stays int, comparisons are 1/0, an output keeps its init value
// on paths that do not assign it). Evaluation uses the reference interpreter.
//
//===----------------------------------------------------------------------===//
#include "FrontendTestUtil.h"

#include "ir/Verifier.h"

#include <gtest/gtest.h>

using namespace rigc;
using namespace rigc::frontend;
using rigc::frontend::test::compile;
using rigc::frontend::test::evalText;
using rigc::frontend::test::Harness;

namespace {

unsigned count(const ir::Function &f, ir::Op op) {
  unsigned n = 0;
  for (const ir::Instr &in : f.body)
    n += in.op == op;
  return n;
}

TEST(Lower, MelIntTyping) {
  EXPECT_EQ(evalText(".O[0] = 1/2;", {}), 0.0f);
  EXPECT_EQ(evalText(".O[0] = 7/2;", {}), 3.0f);
  EXPECT_EQ(evalText(".O[0] = -7/2;", {}), -3.0f); // truncating, as C and MEL
  EXPECT_EQ(evalText(".O[0] = 7%3;", {}), 1.0f);
  EXPECT_EQ(evalText(".O[0] = 1.0/2;", {}), 0.5f);
  EXPECT_EQ(evalText(".O[0] = 1/2.;", {}), 0.5f);
  EXPECT_EQ(evalText(".O[0] = .I[0]/2;", {1}), 0.5f);       // inputs are float
  EXPECT_EQ(evalText(".O[0] = (1 < 2) + (3 == 4);", {}), 1.0f);
  EXPECT_EQ(evalText(".O[0] = (1 < 2) / 2;", {}), 0.0f);    // comparisons are int
  EXPECT_EQ(evalText("int $i = 2.7; .O[0] = $i / 2;", {}), 1.0f);
  EXPECT_EQ(evalText("int $i = -2.7; .O[0] = $i;", {}), -2.0f);
  EXPECT_EQ(evalText("float $f = 1/2; .O[0] = $f;", {}), 0.0f);  // int division, then stored
  EXPECT_EQ(evalText(".O[0] = abs(-3)/2;", {}), 1.0f);       // abs of an int is int
  EXPECT_EQ(evalText(".O[0] = floor(3)/2;", {}), 1.5f);      // other built-ins are float
  EXPECT_EQ(evalText(".O[0] = 5.5 % 2;", {}), 1.5f);         // % is fmod
}

TEST(Lower, IntConversionUsesTrunc) {
  ir::Function f;
  ASSERT_TRUE(compile("int $i = .I[0]; .O[0] = $i;", f));
  EXPECT_EQ(count(f, ir::Op::Trunc), 1u);
  ASSERT_TRUE(compile("int $i = 2; .O[0] = $i;", f));
  EXPECT_EQ(count(f, ir::Op::Trunc), 0u);
  ASSERT_TRUE(compile(".O[0] = 7/2 + 7.0/2;", f));
  EXPECT_EQ(count(f, ir::Op::IDiv), 1u);
  EXPECT_EQ(count(f, ir::Op::Div), 1u);
}

TEST(Lower, IfConversionShapeAndInitOnUnassignedPath) {
  ir::Function f;
  std::string text = "if (.I[0] > 0) .O[0] = 5; .O[1] = 2;";
  Harness h;
  std::vector<ast::Expression> out;
  ASSERT_TRUE(readXmlBuffer(h.add("<expression ixp=\"" + text + "\" o0=\"A.tx\" o1=\"A.ty\" "
                                  "init=\"7 9\" i0=\"B.rx\"/>", "a.xml"),
                            h.sm, h.diag, out)) << h.text();
  ASSERT_TRUE(lowerToIR(out[0], h.diag, f)) << h.text();
  std::string error;
  EXPECT_TRUE(ir::verify(f, error)) << error;
  EXPECT_EQ(count(f, ir::Op::Select), 1u);
  EXPECT_EQ(f.outputs[0].init, 7.0f);
  const ir::Instr &sel = f.at(f.outputs[0].value);
  ASSERT_EQ(sel.op, ir::Op::Select);
  EXPECT_EQ(f.at(sel.operands[0]).op, ir::Op::CmpGt);
  EXPECT_EQ(f.at(sel.operands[1]).imm, 5.0f);
  EXPECT_EQ(f.at(sel.operands[2]).op, ir::Op::Const);
  EXPECT_EQ(f.at(sel.operands[2]).imm, 7.0f); // the init value on the other path
  float in1[] = {1}, in2[] = {-1};
  EXPECT_EQ(ir::interpret(f, in1), (std::vector<float>{5, 2}));
  EXPECT_EQ(ir::interpret(f, in2), (std::vector<float>{7, 2}));
  // Every instruction carries a location in a.xml.
  for (const ir::Instr &in : f.body)
    EXPECT_TRUE(in.loc.valid());
  EXPECT_EQ(f.name, "A_translateX"); // its output plug o0="A.tx", canonical
  EXPECT_EQ(f.source, text);
  EXPECT_EQ(f.inputs[0].plug, "B.rotateX");
}

TEST(Lower, UnchangedVariablesAreNotSelected) {
  ir::Function f;
  ASSERT_TRUE(compile("float $a = 1; float $b = 2; if (.I[0]) { $a = 3; } else { $a = 4; } "
                      ".O[0] = $a + $b;", f));
  EXPECT_EQ(count(f, ir::Op::Select), 1u);
  EXPECT_EQ(ir::interpret(f, std::vector<float>{1}).at(0), 5.0f);
  EXPECT_EQ(ir::interpret(f, std::vector<float>{0}).at(0), 6.0f);
}

// If-conversion undoes each branch from its journal of assignments: the else branch must start
// from the values before the if, a local declared in a branch (or shadowing an outer one) must
// not leak into the merge, and a nested if's merge is itself an assignment the outer if merges.
// Expected values worked by hand for each input.
TEST(Lower, BranchesStartFromTheStateBeforeTheIf) {
  std::string text =
      "float $a = 1; float $b = 10; "
      "if (.I[0] > 0) { $a = $a + 1; float $b = 100; $a = $a + $b; "  // then: $a = 102; this $b
      "  if (.I[1] > 0) { $b = $b + 5; } else { $a = 0; } }"             // is the block's (105), or $a = 0
      "else { $b = $a * 3; }"                                          // else sees $a == 1: $b = 3
      ".O[0] = $a; .O[1] = $b;";
  auto run = [&](float x, float y) {
    return std::make_pair(evalText(text, {x, y}, 0), evalText(text, {x, y}, 1));
  };
  EXPECT_EQ(run(1, 1), std::make_pair(102.0f, 10.0f));
  EXPECT_EQ(run(1, -1), std::make_pair(0.0f, 10.0f));
  EXPECT_EQ(run(-1, 1), std::make_pair(1.0f, 3.0f));
  // Only the variables a branch assigns are merged: $c is never selected.
  ir::Function f;
  ASSERT_TRUE(compile("float $c = .I[0]; float $d = 0; if (.I[1]) $d = 1; .O[0] = $c + $d;", f));
  EXPECT_EQ(count(f, ir::Op::Select), 1u);
  // A local redeclared in the branch's own block is an assignment to the branch's local.
  EXPECT_EQ(evalText("float $x = 2; if (.I[0]) { float $x = 5; float $x = 6; .O[1] = $x; } .O[0] = $x;",
                     {1}, 0), 2.0f);
}

TEST(Lower, ElseIfChainsAndNesting) {
  std::string text = "if (.I[0] < 0) .O[0] = -1; else if (.I[0] == 0) .O[0] = 0; "
                     "else { if (.I[0] > 10) { .O[0] = 10; } else .O[0] = 1; }";
  EXPECT_EQ(evalText(text, {-5}), -1.0f);
  EXPECT_EQ(evalText(text, {0}), 0.0f);
  EXPECT_EQ(evalText(text, {20}), 10.0f);
  EXPECT_EQ(evalText(text, {3}), 1.0f);
}

TEST(Lower, LocalsAreScopedToTheirBlock) {
  EXPECT_EQ(evalText("float $x = 1; { float $x = 5; .O[1] = $x; } .O[0] = $x;", {}, 0), 1.0f);
  EXPECT_EQ(evalText("float $x = 1; { float $x = 5; .O[1] = $x; } .O[0] = $x;", {}, 1), 5.0f);
  EXPECT_EQ(evalText("float $x; .O[0] = $x + 2;", {}), 2.0f); // declared locals start at 0
  EXPECT_EQ(evalText("$y = .I[0] * 2; .O[0] = $y;", {3}), 6.0f); // implicit declaration
  ir::Function f;
  std::string errors;
  EXPECT_FALSE(compile("if (.I[0]) { float $t = 2; } .O[0] = $t;", f, &errors));
  EXPECT_NE(errors.find("<expr>:1:38: error: use of undeclared local '$t'"), std::string::npos)
      << errors;
  EXPECT_NE(errors.find("note: '$t' was declared in an inner block here"), std::string::npos);
  EXPECT_FALSE(compile("float $x = $x + 1; .O[0] = $x;", f, &errors));
  EXPECT_NE(errors.find("<expr>:1:12: error: use of undeclared local '$x'"), std::string::npos)
      << errors;
}

TEST(Lower, TernaryLogicAndUnary) {
  EXPECT_EQ(evalText(".O[0] = .I[0] > 1 ? 10 : 20;", {2}), 10.0f);
  EXPECT_EQ(evalText(".O[0] = .I[0] > 1 ? 10 : 20;", {0}), 20.0f);
  EXPECT_EQ(evalText(".O[0] = .I[0] && .I[1] || !.I[2];", {1, 0, 0}), 1.0f);
  EXPECT_EQ(evalText(".O[0] = .I[0] && .I[1] || !.I[2];", {1, 0, 1}), 0.0f);
  EXPECT_EQ(evalText(".O[0] = - -.I[0] + +.I[1];", {3, 4}), 7.0f);
  EXPECT_EQ(evalText(".O[0] = clamp(4, 6, .I[0]);", {22}), 6.0f);
  EXPECT_EQ(evalText(".O[0] = linstep(1, 3, 2.5);", {}), 0.75f);
}

TEST(Lower, NothingIsFolded) {
  ir::Function f;
  ASSERT_TRUE(compile(".O[0] = 2 * 3 + .I[0] + .I[0];", f));
  EXPECT_EQ(count(f, ir::Op::Const), 2u);
  EXPECT_EQ(count(f, ir::Op::Input), 2u);
  EXPECT_EQ(count(f, ir::Op::Mul), 1u);
  EXPECT_EQ(count(f, ir::Op::Add), 2u);
  ASSERT_TRUE(compile(".O[0] = +.I[0];", f));
  EXPECT_EQ(f.body.size(), 1u); // unary plus adds nothing
}

TEST(Lower, SemanticErrorsAndWarnings) {
  ir::Function f;
  std::string errors;
  EXPECT_FALSE(compile(".O[0] = 1; .O[1] = .O[0] + 1;", f, &errors));
  EXPECT_NE(errors.find("<expr>:1:20: error: cannot read output '.O[0]'"), std::string::npos)
      << errors;
  EXPECT_FALSE(compile(".O[0] = .I[0] / 0;\n.O[1] = .I[0] % -0.0;", f, &errors));
  EXPECT_NE(errors.find("<expr>:1:17: error: division by zero"), std::string::npos) << errors;
  EXPECT_NE(errors.find("<expr>:2:17: error: remainder ('%') by zero"), std::string::npos);
  EXPECT_TRUE(compile(".O[0] = .I[0] * (1/3) + 4/2;", f, &errors));
  EXPECT_NE(errors.find("<expr>:1:19: warning: integer division 1/3 is 0 in MEL; write 1.0/3 "
                        "for a fraction"), std::string::npos) << errors;
  // 4/2 is exact: one warning only (for 1/3).
  EXPECT_EQ(errors.find("warning:"), errors.rfind("warning:")) << errors;
  EXPECT_FALSE(compile(".O[0] = $nope;", f, &errors));
  EXPECT_NE(errors.find("use of undeclared local '$nope'"), std::string::npos);
}

// The seed's worked examples (READING.md), evaluated by hand.
TEST(Lower, SeedExampleA) {
  std::string a = "if (.I[0]<0){.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}"
                  "else{.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}";
  // -12 + 1 + 1 + 1 + 1 and -12 - 1 + 0 + 0 + 0.
  EXPECT_EQ(evalText(a, {-30, 30, 50, 20}), -8.0f);
  EXPECT_EQ(evalText(a, {30, 0, 0, 0}), -13.0f);
}

TEST(Lower, SeedExampleB) {
  std::string b = "if (.I[0]<0){.O[0] =(.I[0]/-5)+(.I[1]/-3)+(.I[2]/-40);}"
                  "else{.O[0] =(.I[0]/3)+(.I[1]/-3)+(.I[2]/-40);}";
  EXPECT_EQ(evalText(b, {-10, 0, 0}), 2.0f);   // -10/-5
  EXPECT_EQ(evalText(b, {9, -6, 80}), 3.0f);   // 9/3 + 2 - 2
  EXPECT_EQ(evalText(b, {-5, 3, 40}), -1.0f);  // 1 - 1 - 1
}

TEST(Lower, SeedExampleC) {
  std::string c = "if(.I[0]>=25){.O[0]=((.I[0]-25)/4)+(.I[1]/-60);}else{.O[0]=(.I[1]/-60);}";
  EXPECT_EQ(evalText(c, {29, -120}), 3.0f);  // 1 + 2
  EXPECT_EQ(evalText(c, {25, 60}), -1.0f);   // boundary takes the then branch: 0 - 1
  EXPECT_EQ(evalText(c, {20, 120}), -2.0f);
}

// Lines of the "Test Data Analysis" slide (OCR repaired; the else branches of
// the two if-expressions are cut off on the slide and are filled in here).
TEST(Lower, SeedSlideXmlLines) {
  Harness h;
  std::vector<ast::Expression> out;
  std::string xml =
      "<expressions>\n"
      "<expression ixp=\".O[0] = 10 + .I[0]/70;\" o0=\"LeftBack_AUTO.translateZ\" init=\"10\" i0=\"LeftShoulder.rotateX\"/>\n"
      "<expression ixp=\".O[0]=.I[0]\" o0=\"HipsMK_AUTO.translateZ\" init=\"1.254\" i0=\"Hips.translateZ\"/>\n"
      "<expression ixp=\".O[0]= (.I[0] - 102.79)/15\" o0=\"RightFootMK_AUTO.translateY\" init=\"0.0004\" i0=\"RightFootMK.translateY\"/>\n"
      "<expression ixp=\".O[0] = 8.321 + .I[0]/180 + .I[1]/180\" o0=\"LeftBreast_AUTO.translateY\" init=\"8.321\" i0=\"a.rx\" i1=\"b.rx\"/>\n"
      "<expression ixp=\"if (.I[0]&lt;0)&#13;&#10;{.O[0] = 13 - (.I[1]/-15) - (.I[0]/-40);}&#13;&#10;else&#13;&#10;{.O[0] = 13;}\" o0=\"LeftRearShoulderStrap_DYN.translateZ\" init=\"13\" i0=\"LeftArm.rotateY\" i1=\"LeftArm.rotateZ\"/>\n"
      "<expression ixp=\"if ((.I[0]) &gt; 0)&#13;&#10;{.O[0] = -12 + .I[0]/-20;}&#13;&#10;else&#13;&#10;{.O[0] = -12;}\" o0=\"RightShoulderFront_AUTO.translateY\" init=\"-12\" i0=\"RightShoulder.rotateZ\"/>\n"
      "</expressions>\n";
  ASSERT_TRUE(readXmlBuffer(h.add(xml, "slide.xml"), h.sm, h.diag, out)) << h.text();
  ASSERT_EQ(out.size(), 6u);
  std::vector<std::vector<float>> inputs = {{35}, {4}, {132.79f}, {180, 360}, {-40, 15}, {40}};
  std::vector<float> expected = {10.5f, 4.0f, 2.0f, 11.321f, 13.0f - (-1.0f) - 1.0f, -14.0f};
  for (size_t i = 0; i < out.size(); ++i) {
    ir::Function f;
    ASSERT_TRUE(lowerToIR(out[i], h.diag, f)) << h.text();
    EXPECT_NEAR(ir::interpret(f, inputs[i]).at(0), expected[i], 1e-4) << out[i].text;
  }
  EXPECT_EQ(out[1].init, std::vector<double>{1.254});
}

} // namespace
