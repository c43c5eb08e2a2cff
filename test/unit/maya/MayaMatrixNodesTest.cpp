// Issue 19's matrix and vector nodes read from a scene, lowered and evaluated by the
// reference interpreter, against values worked by hand (each test says how) or, for the
// rotate-order round trip, against the angles that went in. docs/maya-nodes.md gives the
// formulas and their sources.
#include "frontend/Frontend.h"
#include "frontend/MayaAscii.h"
#include "frontend/MayaNodes.h"
#include "ir/Rig.h"
#include "test/support/SceneRig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace rigc;
using namespace rigc::frontend;

namespace {

using Rig = rigc::test::SceneRig;

/// Every channel of joint `j`: translate `t`, rotate `r` (degrees), scale 1.
void channels(std::map<std::string, float> &in, const std::string &j, std::array<float, 3> t,
              std::array<float, 3> r) {
  for (int k = 0; k < 3; ++k) {
    const std::string axis(1, "XYZ"[k]);
    in[j + ".translate" + axis] = t[k];
    in[j + ".rotate" + axis] = r[k];
    in[j + ".scale" + axis] = 1;
  }
}

TEST(MayaMatrixNodes, DecomposeMatrixOfAChildsWorldMatrix) {
  // arm (t 10 0 0, jo 0 0 90, r 30 0 0) under root (t 1 2 3, r 0 0 30). Row vectors: arm's
  // world rotation is Rx(30) Rz(90) Rz(30) = Rx(30) Rz(120), Euler xyz (30, 0, 120); its
  // position (10, 0, 0) Rz(30) + (1, 2, 3) = (1 + 10 cos 30, 2 + 10 sin 30, 3).
  std::map<std::string, float> in;
  channels(in, "root", {1, 2, 3}, {0, 0, 30});
  channels(in, "arm", {10, 0, 0}, {30, 0, 0});
  Rig r("createNode joint -n \"root\";\ncreateNode joint -n \"arm\" -p \"root\";\n"
        "  setAttr \".jo\" -type \"double3\" 0 0 90;\n"
        "createNode decomposeMatrix -n \"dm\";\nconnectAttr \"arm.wm\" \"dm.imat\";\n"
        "connectAttr \"dm.ot\" \"h.t\";\nconnectAttr \"dm.or\" \"h.r\";\n",
        in);
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 1 + 10 * std::sqrt(3.0) / 2, 1e-5);
  EXPECT_NEAR(r.at("h.translateY"), 7, 1e-5);
  EXPECT_NEAR(r.at("h.translateZ"), 3, 1e-5);
  EXPECT_NEAR(r.at("h.rotateX"), 30, 1e-4);
  EXPECT_NEAR(r.at("h.rotateY"), 0, 1e-4);
  EXPECT_NEAR(r.at("h.rotateZ"), 120, 1e-4);
}

TEST(MayaMatrixNodes, ComposeDecomposeRoundTripsEveryRotateOrder) {
  // Away from gimbal lock the decomposition in the order the matrix was built in gives the
  // angles back (the expected values are the inputs).
  for (int order = 0; order < 6; ++order) {
    Rig r("createNode composeMatrix -n \"cm\";\n  setAttr \".ir\" -type \"double3\" 25 -40 65;\n"
          "  setAttr \".inputRotateOrder\" " + std::to_string(order) + ";\n"
          "createNode decomposeMatrix -n \"dm\";\n  setAttr \".ro\" " + std::to_string(order) + ";\n"
          "connectAttr \"cm.omat\" \"dm.imat\";\nconnectAttr \"dm.or\" \"h.r\";\n",
          {});
    ASSERT_TRUE(r.ok) << r.err.str();
    EXPECT_NEAR(r.at("h.rotateX"), 25, 1e-4) << order;
    EXPECT_NEAR(r.at("h.rotateY"), -40, 1e-4) << order;
    EXPECT_NEAR(r.at("h.rotateZ"), 65, 1e-4) << order;
  }
}

TEST(MayaMatrixNodes, MultMatrixAppliesItsFirstElementFirst) {
  // i[0] = translate (d.tx, 0, 0), i[1] = Rz(90) (rows (0 1 0), (-1 0 0), (0 0 1)): the
  // origin moves to (2, 0, 0), then rotates to (0, 2, 0). The other order would give (2, 0, 0).
  Rig r("createNode fourByFourMatrix -n \"f\";\nconnectAttr \"d.tx\" \"f.in30\";\n"
        "createNode multMatrix -n \"m\";\n"
        "  setAttr \".i[1]\" -type \"matrix\" 0 1 0 0 -1 0 0 0 0 0 1 0 0 0 0 1;\n"
        "connectAttr \"f.output\" \"m.i[0]\";\n"
        "createNode pointMatrixMult -n \"p\";\nconnectAttr \"m.o\" \"p.im\";\n"
        "connectAttr \"p.o\" \"h.t\";\n",
        {{"d.translateX", 2.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 0, 1e-6);
  EXPECT_NEAR(r.at("h.translateY"), 2, 1e-6);
  EXPECT_NEAR(r.at("h.translateZ"), 0, 1e-6);
}

TEST(MayaMatrixNodes, InverseMatrixUndoesAScaleAndATranslation) {
  // M = diag(2, 4, 8) with translation (2, 4, d.tz = 8): M^-1 has diag(1/2, 1/4, 1/8) and
  // translation -t M^-1 = (-1, -1, -1); the point (2, 4, 8) maps to (2/2 - 1, ...) = (0, 0, 0).
  Rig r("createNode fourByFourMatrix -n \"f\";\n  setAttr \".in00\" 2;\n  setAttr \".in11\" 4;\n"
        "  setAttr \".in22\" 8;\n  setAttr \".in30\" 2;\n  setAttr \".in31\" 4;\n"
        "connectAttr \"d.tz\" \"f.in32\";\n"
        "createNode inverseMatrix -n \"i\";\nconnectAttr \"f.output\" \"i.imat\";\n"
        "createNode pointMatrixMult -n \"o\";\nconnectAttr \"i.omat\" \"o.im\";\n"
        "connectAttr \"o.o\" \"h.t\";\n"
        "createNode pointMatrixMult -n \"p\";\n  setAttr \".ip\" -type \"double3\" 2 4 8;\n"
        "connectAttr \"i.omat\" \"p.im\";\nconnectAttr \"p.o\" \"g.t\";\n",
        {{"d.translateZ", 8.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  for (const char *axis : {"X", "Y", "Z"}) {
    EXPECT_NEAR(r.at(std::string("h.translate") + axis), -1, 1e-6) << axis;
    EXPECT_NEAR(r.at(std::string("g.translate") + axis), 0, 1e-6) << axis;
  }
}

TEST(MayaMatrixNodes, TransposeMatrixSwapsRowsAndColumns) {
  // in03 = d.tx = 0.25 transposed is element 30, the x translation of a point at the origin.
  Rig r("createNode fourByFourMatrix -n \"f\";\nconnectAttr \"d.tx\" \"f.in03\";\n"
        "createNode transposeMatrix -n \"t\";\nconnectAttr \"f.output\" \"t.imat\";\n"
        "createNode pointMatrixMult -n \"p\";\nconnectAttr \"t.omat\" \"p.im\";\n"
        "connectAttr \"p.ox\" \"h.tx\";\n",
        {{"d.translateX", 0.25f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 0.25, 1e-7);
}

TEST(MayaMatrixNodes, VectorProductDotAndCross) {
  // (1, 2, 3) . (4, 5, 6) = 32; (1, 2, 3) x (4, 5, 6) = (-3, 6, -3).
  Rig r("createNode vectorProduct -n \"dot\";\n  setAttr \".i2\" -type \"float3\" 4 5 6;\n"
        "connectAttr \"d.t\" \"dot.i1\";\nconnectAttr \"dot.ox\" \"h.tx\";\n"
        "createNode vectorProduct -n \"cross\";\n  setAttr \".op\" 2;\n"
        "  setAttr \".i2\" -type \"float3\" 4 5 6;\n"
        "connectAttr \"d.t\" \"cross.i1\";\nconnectAttr \"cross.o\" \"g.t\";\n",
        {{"d.translateX", 1.0f}, {"d.translateY", 2.0f}, {"d.translateZ", 3.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 32, 1e-5);
  EXPECT_NEAR(r.at("g.translateX"), -3, 1e-6);
  EXPECT_NEAR(r.at("g.translateY"), 6, 1e-6);
  EXPECT_NEAR(r.at("g.translateZ"), -3, 1e-6);
}

TEST(MayaMatrixNodes, DistanceAndAngleBetween) {
  // |(0, 0, 0) - (3, 4, 0)| = 5; the angle from (1, 0, 0) to (1, 1, 0) is 45 degrees about
  // (0, 0, 1).
  Rig r("createNode distanceBetween -n \"db\";\nconnectAttr \"d.t\" \"db.p2\";\n"
        "connectAttr \"db.d\" \"h.tx\";\n"
        "createNode angleBetween -n \"ab\";\n  setAttr \".v1\" -type \"double3\" 1 0 0;\n"
        "  setAttr \".v2\" -type \"double3\" 1 1 0;\n"
        "connectAttr \"ab.a\" \"h.rx\";\nconnectAttr \"ab.ax\" \"g.t\";\n",
        {{"d.translateX", 3.0f}, {"d.translateY", 4.0f}, {"d.translateZ", 0.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 5, 1e-6);
  EXPECT_NEAR(r.at("h.rotateX"), 45, 1e-4);
  EXPECT_NEAR(r.at("g.translateZ"), 1, 1e-6);
}

TEST(MayaMatrixNodes, FloatMathOperationsAndRefusals) {
  // floatA = d.tx = 6, floatB = 4: 1 subtract 2, 2 multiply 24, 3 divide 1.5.
  const double want[] = {0, 2, 24, 1.5};
  for (int op = 1; op <= 3; ++op) {
    Rig r("createNode floatMath -n \"fm\";\n  setAttr \"._fb\" 4;\n  setAttr \"._cnd\" " +
              std::to_string(op) + ";\nconnectAttr \"d.tx\" \"fm._fa\";\nconnectAttr \"fm.of\" \"h.tx\";\n",
          {{"d.translateX", 6.0f}});
    ASSERT_TRUE(r.ok) << r.err.str();
    EXPECT_NEAR(r.at("h.translateX"), want[op], 1e-6) << op;
  }
  Rig add("createNode floatMath -n \"fm\";\n  setAttr \"._fb\" 4;\n  setAttr \"._cnd\" 0;\n"
          "connectAttr \"d.tx\" \"fm._fa\";\nconnectAttr \"fm.of\" \"h.tx\";\n",
          {{"d.translateX", 6.0f}});
  EXPECT_FALSE(add.ok);
  EXPECT_NE(add.err.str().find("its .operation is 0; rigc compiles the floatMath operations"), std::string::npos)
      << add.err.str();
}

TEST(MayaMatrixNodes, OnlyAMatrixAttributeReadsAMatrixPlug) {
  // A custom attribute spelt like a matrix element (`d.m01`) into a scalar input is that plug,
  // as before matrices: 2 * 3 = 6.
  Rig r("createNode multDoubleLinear -n \"m\";\n  setAttr \".i2\" 3;\n"
        "connectAttr \"d.m01\" \"m.i1\";\nconnectAttr \"m.o\" \"h.tx\";\n",
        {{"d.m01", 2.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 6, 1e-6);
}

TEST(MayaMatrixNodes, FloatConditionSelectsFloatAWhenTheConditionIsTrue) {
  // outFloat = condition ? floatA : floatB with floatA 3, floatB 7 (docs/maya-nodes.md, the
  // reading the scenes' naming gives): d.tx = 2 (non-zero, true) gives 3, 0 gives 7.
  const std::string scene = "createNode floatCondition -n \"fc\";\n  setAttr \"._fa\" 3;\n"
                            "  setAttr \"._fb\" 7;\nconnectAttr \"d.tx\" \"fc._cnd\";\n"
                            "connectAttr \"fc.of\" \"h.tx\";\n";
  Rig on(scene, {{"d.translateX", 2.0f}}), off(scene, {{"d.translateX", 0.0f}});
  ASSERT_TRUE(on.ok && off.ok) << on.err.str() << off.err.str();
  EXPECT_EQ(on.at("h.translateX"), 3);
  EXPECT_EQ(off.at("h.translateX"), 7);
}

TEST(MayaMatrixNodes, AngleBetweenEulerTurnsVector1IntoVector2) {
  // (1, 0, 0) to (1, 1, 1): q = (v1 x v2, |v1||v2| + v1.v2) = (0, -1, 1, sqrt 3 + 1), s =
  // 2 / |q|^2 = 1 / (3 + sqrt 3). Row vectors: R01 = R02 = s (sqrt 3 + 1) = 1 / sqrt 3, R00 =
  // 1 - 2s = 1 / sqrt 3, R12 = -s, R22 = 1 - s; Euler xyz: y = asin(-1 / sqrt 3), x =
  // atan2(-s, 1 - s) = -15 degrees (tan 15 = 2 - sqrt 3 = s / (1 - s)), z = atan2(1, 1) = 45.
  Rig r("createNode angleBetween -n \"ab\";\n  setAttr \".v1\" -type \"double3\" 1 0 0;\n"
        "  setAttr \".v2\" -type \"double3\" 1 1 1;\nconnectAttr \"ab.eu\" \"h.r\";\n"
        "createNode angleBetween -n \"par\";\n  setAttr \".v1\" -type \"double3\" 0 2 0;\n"
        "  setAttr \".v2\" -type \"double3\" 0 5 0;\nconnectAttr \"par.eu\" \"p.r\";\n",
        {});
  ASSERT_TRUE(r.ok) << r.err.str();
  const double degrees = 180 / std::acos(-1.0);
  EXPECT_NEAR(r.at("h.rotateX"), -15, 1e-4);
  EXPECT_NEAR(r.at("h.rotateY"), -std::asin(1 / std::sqrt(3.0)) * degrees, 1e-4);
  EXPECT_NEAR(r.at("h.rotateZ"), 45, 1e-4);
  // Parallel vectors: no rotation (rigc's rule).
  for (const char *c : {"p.rotateX", "p.rotateY", "p.rotateZ"})
    EXPECT_NEAR(r.at(c), 0, 1e-6) << c;
}

TEST(MayaMatrixNodes, QuaternionPairBlendTakesTheShorterArc) {
  // rotInterpolation 1, weight 0.25, from Rz(0) to Rz(300) = Rz(-60): a quarter of the shorter
  // arc is Rz(-15) (a channel blend would give 75, the longer arc 75 too).
  Rig r("createNode pairBlend -n \"pb\";\n  setAttr \".ri\" 1;\n  setAttr \".w\" 0.25;\n"
        "connectAttr \"d.rz\" \"pb.irz2\";\nconnectAttr \"pb.or\" \"h.r\";\n",
        {{"d.rotateZ", 300.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.rotateX"), 0, 1e-5);
  EXPECT_NEAR(r.at("h.rotateY"), 0, 1e-5);
  EXPECT_NEAR(r.at("h.rotateZ"), -15, 1e-4);
}

} // namespace
