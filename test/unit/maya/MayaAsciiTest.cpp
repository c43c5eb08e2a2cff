// The Maya ASCII reader: statement scanning, MEL strings, unit conversion on
// both sides, constants on inputs, short names, namespaces.
#include "frontend/MayaAscii.h"
#include "frontend/Frontend.h"
#include "ir/Interpreter.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

using namespace rigc;
using namespace rigc::frontend;

namespace {

std::string smallRigPath() { return std::string(RIGC_SOURCE_DIR) + "/test/maya/Inputs/small-rig.ma"; }

TEST(MayaAscii, ScansExpressionNodesAndWiring) {
  SourceManager sm;
  std::ostringstream err;
  DiagnosticEngine diag(sm, err);
  std::string error;
  uint32_t id = sm.addFile(smallRigPath(), error);
  ASSERT_NE(id, 0u) << error;
  std::vector<MayaExpressionNode> nodes;
  ASSERT_TRUE(scanMayaAscii(id, sm, diag, nodes)) << err.str();
  ASSERT_EQ(nodes.size(), 2u);
  const MayaExpressionNode &t = nodes[0];
  EXPECT_EQ(t.name, "tongue_rotate_ex");
  EXPECT_EQ(t.loc.line, 12u);
  // The two string parts are joined and MEL escapes decoded.
  EXPECT_EQ(t.ixp, "//tongue_rotate_ex: say \"hi\"\n.O[0]=.I[0]*.I[1]*clamp(0,1,(.I[2]-9));\n"
                   ".O[1]=.I[1] > 0.5 ? .I[3] : .I[2];");
  ASSERT_EQ(t.ixpOffsets.size(), t.ixp.size());
  ASSERT_EQ(t.inputs.size(), 4u);
  EXPECT_EQ(t.inputs[0].plug, "Tongue_M.rotateX");
  // Maya's radians-to-degrees conversion on an angle: the plug holds degrees, no multiply.
  EXPECT_DOUBLE_EQ(t.inputs[0].conversion, 57.295779513082323);
  EXPECT_EQ(t.inputs[0].conversions, 1u);
  EXPECT_TRUE(t.inputs[0].angular);
  EXPECT_EQ(t.inputs[0].factor, 1.0);
  EXPECT_EQ(t.inputs[1].plug, "Tongue_M.rotateWeight");
  EXPECT_EQ(t.inputs[2].plug, "");
  EXPECT_DOUBLE_EQ(*t.inputs[2].constant, 10);
  EXPECT_DOUBLE_EQ(*t.inputs[3].constant, 0.5);
  ASSERT_EQ(t.outputs.size(), 2u);
  EXPECT_EQ(t.outputs[0].plug, "|grp|c_GRP_tongue_joint2.rotateX");
  EXPECT_DOUBLE_EQ(t.outputs[0].conversion, 0.017453292519943295);
  EXPECT_TRUE(t.outputs[0].angular);
  EXPECT_EQ(t.outputs[0].factor, 1.0);
  EXPECT_EQ(t.outputs[1].plug, "grp.translateY");
  EXPECT_TRUE(t.timeConnected);
  const MayaExpressionNode &s = nodes[1];
  EXPECT_EQ(s.name, "ns:simple_ex");
  ASSERT_EQ(s.inputs.size(), 1u);
  EXPECT_EQ(s.inputs[0].plug, "ctrl:node.translateX");
  ASSERT_EQ(s.outputs.size(), 1u);
  EXPECT_EQ(s.outputs[0].plug, "ctrl:other.scaleZ");
}

TEST(MayaAscii, FoldsConversionFactorsAndConstants) {
  SourceManager sm;
  std::ostringstream err;
  DiagnosticEngine diag(sm, err);
  std::vector<ast::Expression> exprs;
  ASSERT_TRUE(readFile(smallRigPath(), sm, diag, exprs)) << err.str();
  ASSERT_EQ(exprs.size(), 2u);
  ASSERT_EQ(exprs[0].inputs.size(), 2u); // only the connected inputs remain
  EXPECT_EQ(exprs[0].inputs[0], "Tongue_M.rotateX");
  EXPECT_EQ(exprs[0].inputs[1], "Tongue_M.rotateWeight");
  ir::Function f;
  ASSERT_TRUE(lowerToIR(exprs[0], diag, f)) << err.str();
  // The plugs hold degrees: rx = 30 degrees reads as 30 (Maya's x57.29578 of its radians);
  // * weight 2 * clamp(0,1,10-9) = 60 degrees, written as 60 (Maya's x0.0174533 to radians).
  float in[] = {30.0f, 2.0f};
  auto out = ir::interpret(f, in);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], 60.0f);
  EXPECT_EQ(out[1], 0.5f); // weight 2 > 0.5 picks the stored constant in[3]
  ir::Function g;
  ASSERT_TRUE(lowerToIR(exprs[1], diag, g)) << err.str();
  float x[] = {0.25f};
  EXPECT_EQ(ir::interpret(g, x)[0], 62.5f);
}

TEST(MayaAscii, ErrorsPointIntoTheSceneFile) {
  SourceManager sm;
  std::ostringstream err;
  DiagnosticEngine diag(sm, err);
  uint32_t id = sm.addBuffer("bad.ma",
                             "//Maya ASCII 2018 scene\n"
                             "createNode expression -n \"e\";\n"
                             "\tsetAttr \".ixp\" -type \"string\" \".O[0] = .I[0] +\\n  clmap(0, 1, .I[0]);\";\n"
                             "connectAttr \"a.tx\" \"e.in[0]\";\n"
                             "connectAttr \"e.out[0]\" \"b.tx\";\n");
  std::vector<ast::Expression> exprs;
  EXPECT_FALSE(readMayaAsciiBuffer(id, sm, diag, exprs));
  // `clmap` is on line 3 of the file, column 52 (after the escaped newline and two spaces).
  EXPECT_NE(err.str().find("bad.ma:3:52: error: unknown function 'clmap'"), std::string::npos)
      << err.str();
}

//===----------------------------------------------------------------------===//
// Units: what each wire compiles to (MayaAscii.h, "Units"). Expected factors
// by hand: an angle plug holds degrees, Maya's internal value is radians, and
// a unitConversion multiplies the internal value.
//===----------------------------------------------------------------------===//

/// Scans `body` (after a header) and returns its only expression node.
MayaExpressionNode scanOne(const std::string &body, std::string *errors = nullptr) {
  SourceManager sm;
  std::ostringstream err;
  DiagnosticEngine diag(sm, err);
  uint32_t id = sm.addBuffer("u.ma", "//Maya ASCII 2018 scene\n" + body);
  std::vector<MayaExpressionNode> nodes;
  bool ok = scanMayaAscii(id, sm, diag, nodes);
  if (errors)
    *errors = err.str();
  EXPECT_TRUE(ok || errors) << err.str();
  return nodes.empty() ? MayaExpressionNode{} : nodes[0];
}

const double kPi = 3.14159265358979323846;

std::string wire(const std::string &from, const std::string &to, double cf) {
  char factor[32];
  std::snprintf(factor, sizeof factor, "%.17g", cf); // as Maya writes .cf
  return "createNode unitConversion -n \"uc\";\n\tsetAttr \".cf\" " + std::string(factor) + ";\n"
         "connectAttr \"" + from + "\" \"uc.i\";\nconnectAttr \"uc.o\" \"" + to + "\";\n";
}

TEST(MayaAsciiUnits, MayasAngleConversionsAreTheDegreesThePlugHolds) {
  MayaExpressionNode in = scanOne("createNode expression -n \"e\";\n" +
                                  wire("J.rz", "e.in[0]", 57.295779513082323));
  EXPECT_EQ(in.inputs.at(0).factor, 1.0);
  MayaExpressionNode out = scanOne("createNode expression -n \"e\";\n" +
                                   wire("e.out[0]", "J.rx", 0.017453292519943295));
  EXPECT_EQ(out.outputs.at(0).factor, 1.0);
}

TEST(MayaAsciiUnits, AnAngleWiredStraightInReadsRadians) {
  // No unitConversion: the expression sees Maya's internal radians (a scene in radians, or
  // Convert units: None), so the degree plug is multiplied by pi/180 in, 180/pi out.
  MayaExpressionNode e = scanOne("currentUnit -a radian;\ncreateNode expression -n \"e\";\n"
                                 "connectAttr \"J.rz\" \"e.in[0]\";\n"
                                 "connectAttr \"e.out[0]\" \"K.jointOrientY\";\n");
  EXPECT_TRUE(e.inputs.at(0).angular);
  EXPECT_NEAR(e.inputs.at(0).factor, kPi / 180, 1e-15);
  EXPECT_NEAR(e.outputs.at(0).factor, 180 / kPi, 1e-12);
}

TEST(MayaAsciiUnits, OtherFactorsStayMultiplies) {
  // A linear conversion (a millimetre scene: x0.1 from the expression's mm to cm) is kept.
  MayaExpressionNode mm = scanOne("createNode expression -n \"e\";\n" + wire("e.out[0]", "G.tz", 0.1));
  EXPECT_FALSE(mm.outputs.at(0).angular);
  EXPECT_DOUBLE_EQ(mm.outputs.at(0).factor, 0.1);
  // A plain scaler on a custom attribute rigc has no unit for.
  MayaExpressionNode scale = scanOne("createNode expression -n \"e\";\n" + wire("C.weight", "e.in[0]", 0.1));
  EXPECT_DOUBLE_EQ(scale.inputs.at(0).factor, 0.1);
  // A scaler on an angle multiplies Maya's radians: the degree plug * pi/180 * 0.1.
  MayaExpressionNode angle = scanOne("createNode expression -n \"e\";\n" + wire("J.rx", "e.in[0]", 0.1));
  EXPECT_NEAR(angle.inputs.at(0).factor, 0.1 * kPi / 180, 1e-15);
  // 180/pi on a translate is a user's multiply, not a unit change.
  MayaExpressionNode t = scanOne("createNode expression -n \"e\";\n" + wire("J.tx", "e.in[0]", 57.295779513082323));
  EXPECT_FALSE(t.inputs.at(0).angular);
  EXPECT_DOUBLE_EQ(t.inputs.at(0).factor, 57.295779513082323);
}

TEST(MayaAsciiUnits, CustomAnglesByTheirDeclarationOrTheirConversion) {
  // A doubleAngle attribute the scene adds is an angle: wired straight in, it reads radians.
  MayaExpressionNode declared = scanOne("createNode transform -n \"C\";\n"
                                        "\taddAttr -ci true -sn \"bd\" -ln \"bend\" -at \"doubleAngle\";\n"
                                        "createNode expression -n \"e\";\n"
                                        "connectAttr \"C.bend\" \"e.in[0]\";\n");
  EXPECT_TRUE(declared.inputs.at(0).angular);
  EXPECT_NEAR(declared.inputs.at(0).factor, kPi / 180, 1e-15);
  // An attribute of an unknown node that Maya's pi/180 conversion feeds is an angle.
  MayaExpressionNode converted = scanOne("createNode expression -n \"e\";\n" +
                                         wire("e.out[0]", "bend1.curvature", 0.017453292519943295));
  EXPECT_TRUE(converted.outputs.at(0).angular);
  EXPECT_EQ(converted.outputs.at(0).factor, 1.0);
}

TEST(MayaAsciiWiring, AnExpressionFeedingAnotherSharesOnePlug) {
  SourceManager sm;
  std::ostringstream err;
  DiagnosticEngine diag(sm, err);
  uint32_t id = sm.addBuffer("chain.ma", "//Maya ASCII 2018 scene\n"
                                         "createNode expression -n \"e1\";\n"
                                         "\tsetAttr \".ixp\" -type \"string\" \".O[0] = .I[0] * 2;\";\n"
                                         "createNode expression -n \"e2\";\n"
                                         "\tsetAttr \".ixp\" -type \"string\" \".O[0] = .I[0] + 1;\";\n"
                                         "connectAttr \"B.ty\" \"e1.in[0]\";\n"
                                         "connectAttr \"e1.out[0]\" \"e2.in[0]\";\n"
                                         "connectAttr \"e2.out[0]\" \"C.ty\";\n");
  std::vector<ast::Expression> exprs;
  ASSERT_TRUE(readMayaAsciiBuffer(id, sm, diag, exprs)) << err.str();
  ASSERT_EQ(exprs.size(), 2u);
  EXPECT_EQ(exprs[0].outputs, std::vector<std::string>{"e1.output[0]"});
  EXPECT_EQ(exprs[1].inputs, std::vector<std::string>{"e1.output[0]"});
  // With a real destination too, both read and write that plug, with its factor undone:
  // e1 writes J.rx through pi/180 (degrees), e2 reads e1's value, so e2 reads J.rx * 1.
  uint32_t id2 = sm.addBuffer("fan.ma", "//Maya ASCII 2018 scene\n"
                                        "createNode expression -n \"e1\";\n"
                                        "createNode expression -n \"e2\";\n" +
                                            wire("e1.out[0]", "J.rx", 0.5) +
                                            "connectAttr \"e1.out[0]\" \"e2.in[0]\";\n");
  std::vector<MayaExpressionNode> nodes;
  ASSERT_TRUE(scanMayaAscii(id2, sm, diag, nodes)) << err.str();
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_EQ(nodes[0].outputs.at(0).plug, "J.rotateX");
  // J.rx (degrees) = value * 0.5 (radians) * 180/pi, so value = J.rx / (0.5 * 180/pi).
  EXPECT_NEAR(nodes[0].outputs[0].factor, 0.5 * 180 / kPi, 1e-12);
  EXPECT_EQ(nodes[1].inputs.at(0).plug, "J.rotateX");
  EXPECT_NEAR(nodes[1].inputs[0].factor, 1 / (0.5 * 180 / kPi), 1e-15);
}

} // namespace
