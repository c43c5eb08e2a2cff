// The Maya ASCII reader: statement scanning, MEL strings, unit conversion on
// both sides, constants on inputs, short names, namespaces.
#include "frontend/MayaAscii.h"
#include "frontend/Frontend.h"
#include "ir/Interpreter.h"

#include <gtest/gtest.h>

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
  EXPECT_DOUBLE_EQ(t.inputs[0].factor, 57.295779513082323);
  EXPECT_EQ(t.inputs[1].plug, "Tongue_M.rotateWeight");
  EXPECT_EQ(t.inputs[2].plug, "");
  EXPECT_DOUBLE_EQ(*t.inputs[2].constant, 10);
  EXPECT_DOUBLE_EQ(*t.inputs[3].constant, 0.5);
  ASSERT_EQ(t.outputs.size(), 2u);
  EXPECT_EQ(t.outputs[0].plug, "|grp|c_GRP_tongue_joint2.rotateX");
  EXPECT_DOUBLE_EQ(t.outputs[0].factor, 0.017453292519943295);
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
  // rx = 0.5 rad reads as 28.6479 degrees; * weight 2 * clamp(0,1,10-9) = 57.2958
  // degrees, written back through 0.0174533: 1 radian.
  float in[] = {0.5f, 2.0f};
  auto out = ir::interpret(f, in);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0], 1.0f, 1e-6f);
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
                             "createNode expression -n \"e\";\n"
                             "\tsetAttr \".ixp\" -type \"string\" \".O[0] = .I[0] +\\n  clmap(0, 1, .I[0]);\";\n"
                             "connectAttr \"a.tx\" \"e.in[0]\";\n"
                             "connectAttr \"e.out[0]\" \"b.tx\";\n");
  std::vector<ast::Expression> exprs;
  EXPECT_FALSE(readMayaAsciiBuffer(id, sm, diag, exprs));
  // `clmap` is on line 2 of the file, column 52 (after the escaped newline and two spaces).
  EXPECT_NE(err.str().find("bad.ma:2:52: error: unknown function 'clmap'"), std::string::npos)
      << err.str();
}

} // namespace
