// Issue 19 §3's constraints read from a scene, lowered and evaluated by the reference
// interpreter, against values worked by hand (each test says how; row vectors, p' = p * M).
// docs/maya-nodes.md, "Constraints", gives the formulas and their sources.
#include "frontend/MayaNodes.h"
#include "test/support/SceneRig.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rigc;
using namespace rigc::frontend;

namespace {

using Rig = rigc::test::SceneRig;

/// A target `t` (a transform at the top, so its parent matrix is the identity) connected
/// into `c.tg[i]` with children `children` (`t` -> `tt`, ...), weighted through alias `alias`.
std::string target(const std::string &c, int i, const std::string &t, const std::string &alias,
                   std::initializer_list<std::pair<const char *, const char *>> children) {
  std::string s = "connectAttr \"" + t + ".pm\" \"" + c + ".tg[" + std::to_string(i) + "].tpm\";\n" +
                  "connectAttr \"" + c + "." + alias + "\" \"" + c + ".tg[" + std::to_string(i) + "].tw\";\n";
  for (const auto &[from, to] : children)
    s += "connectAttr \"" + t + "." + from + "\" \"" + c + ".tg[" + std::to_string(i) + "]." + to + "\";\n";
  return s;
}

/// Constraint `c` of type `type` with weight aliases `aliases` (short name, -dv 1).
std::string constraint(const std::string &type, const std::string &c, std::initializer_list<const char *> aliases) {
  std::string s = "createNode " + type + " -n \"" + c + "\";\n";
  for (const char *a : aliases)
    s += "  addAttr -ci true -k true -sn \"" + std::string(a) + "\" -ln \"" + c + "_" + a +
         "\" -dv 1 -min 0 -at \"double\";\n";
  return s;
}

/// Constraint `c` of type `type` on two targets a (weight 1) and b (weight `bWeight`), each
/// target's channel `from` into its `.tg[i].<to>`, the output `out` driving `h.<channel>`.
Rig twoTargets(const std::string &type, const std::string &c, const std::string &bWeight, const char *from,
               const char *to, const std::string &out, const std::string &channel,
               const std::map<std::string, float> &inputs) {
  return Rig(constraint(type, c, {"w0", "w1"}) + "  setAttr \".w1\" " + bWeight + ";\n" +
                 "createNode transform -n \"a\";\ncreateNode transform -n \"b\";\n" +
                 target(c, 0, "a", "w0", {{from, to}}) + target(c, 1, "b", "w1", {{from, to}}) + "connectAttr \"" +
                 c + "." + out + "\" \"h." + channel + "\";\n",
             inputs);
}

TEST(MayaConstraints, TheConstraintTypesAreRowsOfTheTable) {
  for (const char *type : {"pointConstraint", "orientConstraint", "parentConstraint", "scaleConstraint", "aimConstraint"})
    EXPECT_NE(findMayaNodeType(type), nullptr) << type;
  EXPECT_EQ(findMayaNodeType("poleVectorConstraint"), nullptr);
  // The target children as Maya writes them, and the canonical names of their plugs.
  EXPECT_EQ(canonicalMayaPlug("parentConstraint", "pc.tg[1].tot"), "pc.target[1].targetOffsetTranslate");
  EXPECT_EQ(canonicalMayaPlug("parentConstraint", "pc.tg[0].tpm"), "pc.target[0].targetParentMatrix");
  EXPECT_EQ(canonicalMayaPlug("orientConstraint", "oc.crz"), "oc.constraintRotateZ");
}

TEST(MayaConstraints, PointWeightsFollowTheAliasConnectionNotItsIndex) {
  // Alias w5 (weight 3) drives tg[0] at a (2, 0, 0), alias w0 (weight 1) drives tg[1] at
  // b (0, 4, 0): P = (3 (2, 0, 0) + (0, 4, 0)) / 4 = (1.5, 1, 0). Reading w0 as tg[0]'s weight
  // would give (0.5, 3, 0).
  Rig r(constraint("pointConstraint", "pc", {"w5", "w0"}) + "  setAttr \".w5\" 3;\n" +
        "createNode transform -n \"a\";\ncreateNode transform -n \"b\";\n" +
            target("pc", 0, "a", "w5", {{"t", "tt"}}) + target("pc", 1, "b", "w0", {{"t", "tt"}}) +
            "connectAttr \"pc.ct\" \"h.t\";\n",
        {{"a.translateX", 2.0f}, {"a.translateY", 0.0f}, {"a.translateZ", 0.0f},
         {"b.translateX", 0.0f}, {"b.translateY", 4.0f}, {"b.translateZ", 0.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 1.5, 1e-5);
  EXPECT_NEAR(r.at("h.translateY"), 1, 1e-5);
  EXPECT_NEAR(r.at("h.translateZ"), 0, 1e-5);
}

TEST(MayaConstraints, AWeightDrivenAtRunTimeBlends) {
  // w1 = d.tx through a connection (an IK/FK switch): targets at x = 0 and x = 10 with weights
  // 1 and 0.25 give x = 10 * 0.25 / 1.25 = 2.
  Rig r(constraint("pointConstraint", "pc", {"w0", "w1"}) +
        "createNode transform -n \"a\";\ncreateNode transform -n \"b\";\n" +
            target("pc", 0, "a", "w0", {{"tx", "ttx"}}) + target("pc", 1, "b", "w1", {{"tx", "ttx"}}) +
            "connectAttr \"d.tx\" \"pc.w1\";\nconnectAttr \"pc.ctx\" \"h.tx\";\n",
        {{"a.translateX", 0.0f}, {"b.translateX", 10.0f}, {"d.translateX", 0.25f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 2, 1e-5);
}

TEST(MayaConstraints, OrientShortestTakesTheShorterArc) {
  // Targets about Z at 170 and -170 degrees, weights 1 and 1, Shortest: the shorter arc passes
  // 180 (the halfway rotation is Rz(180), whose Euler z is +-180); the longer would pass 0.
  // Longest (.int 3) with two targets: Rz(0).
  const std::string body = "createNode transform -n \"a\";\ncreateNode transform -n \"b\";\n" +
                           target("oc", 0, "a", "w0", {{"r", "tr"}}) + target("oc", 1, "b", "w1", {{"r", "tr"}}) +
                           "connectAttr \"oc.crz\" \"h.rz\";\n";
  const std::string head = constraint("orientConstraint", "oc", {"w0", "w1"});
  const std::map<std::string, float> in{{"a.rotateX", 0.0f}, {"a.rotateY", 0.0f}, {"a.rotateZ", 170.0f},
                                        {"b.rotateX", 0.0f}, {"b.rotateY", 0.0f}, {"b.rotateZ", -170.0f}};
  Rig shortest(head + "  setAttr \".int\" 2;\n" + body, in);
  ASSERT_TRUE(shortest.ok) << shortest.err.str();
  EXPECT_NEAR(std::fabs(shortest.at("h.rotateZ")), 180, 1e-3);
  Rig longest(head + "  setAttr \".int\" 3;\n" + body, in);
  ASSERT_TRUE(longest.ok) << longest.err.str();
  EXPECT_NEAR(longest.at("h.rotateZ"), 0, 1e-3);
}

TEST(MayaConstraints, ParentOffsetIsInTheTargetsSpace) {
  // One target a, r (0, 0, 90), at (1, 0, 0), tot (2, 0, 0), tor (0, 0, 30): the child's
  // position is (2, 0, 0) Rz(90) + (1, 0, 0) = (1, 2, 0) and its rotation Rz(30) Rz(90) =
  // Rz(120). The driven joint's jo (0, 0, 20) comes out of its rotate: rz = 100.
  Rig r("createNode joint -n \"h\";\n  setAttr \".jo\" -type \"double3\" 0 0 20;\n"
        + constraint("parentConstraint", "pc", {"w0"}) +
        "  setAttr \".tg[0].tot\" -type \"double3\" 2 0 0;\n"
        "  setAttr \".tg[0].tor\" -type \"double3\" 0 0 30;\n"
        "createNode transform -n \"a\";\n" +
            target("pc", 0, "a", "w0", {{"t", "tt"}, {"r", "tr"}, {"ro", "tro"}}) +
            "connectAttr \"h.jo\" \"pc.cjo\";\nconnectAttr \"pc.ct\" \"h.t\";\nconnectAttr \"pc.cr\" \"h.r\";\n",
        {{"a.translateX", 1.0f}, {"a.translateY", 0.0f}, {"a.translateZ", 0.0f},
         {"a.rotateX", 0.0f}, {"a.rotateY", 0.0f}, {"a.rotateZ", 90.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.translateX"), 1, 1e-5);
  EXPECT_NEAR(r.at("h.translateY"), 2, 1e-5);
  EXPECT_NEAR(r.at("h.rotateZ"), 100, 1e-4);
}

TEST(MayaConstraints, ScaleIsAWeightedGeometricMean) {
  // Weights 1 and 3, scales 1 and 16 on X: 16^(3/4) = 8 (the arithmetic mean would be 12.25).
  Rig r = twoTargets("scaleConstraint", "sc", "3", "sx", "tsx", "csx", "sx", {{"a.scaleX", 1.0f}, {"b.scaleX", 16.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.scaleX"), 8, 1e-4);
}

TEST(MayaConstraints, AimXAtATargetAlongZ) {
  // Aim X (the default), up Y, worldUpType vector (0, 1, 0), the target on +Z: the frame has
  // rows d' = (0, 0, 1), w' = (0, 1, 0), d' x w' = (-1, 0, 0), which is Ry(-90) (rows (c, 0, -s),
  // (0, 1, 0), (s, 0, c) at -90 degrees).
  Rig r(constraint("aimConstraint", "ac", {"w0"}) + "  setAttr \".wut\" 3;\n" +
            "createNode transform -n \"a\";\n" + target("ac", 0, "a", "w0", {{"t", "tt"}}) +
            "connectAttr \"ac.cr\" \"h.r\";\n",
        {{"a.translateX", 0.0f}, {"a.translateY", 0.0f}, {"a.translateZ", 5.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.rotateX"), 0, 1e-4);
  EXPECT_NEAR(r.at("h.rotateY"), -90, 1e-3);
  EXPECT_NEAR(r.at("h.rotateZ"), 0, 1e-4);
}

// The modes whose formulas are rigc's stated readings (docs/maya-nodes.md, "Constraints").

/// An aimConstraint `ac` on h (no parent: cpim = I, rotate order xyz) with `settings`, its one
/// target a (at the top) at `target`.
Rig aimAt(const std::string &settings, float x, float y, float z) {
  return Rig(constraint("aimConstraint", "ac", {"w0"}) + settings + "createNode transform -n \"a\";\n" +
                 target("ac", 0, "a", "w0", {{"t", "tt"}}) + "connectAttr \"ac.cr\" \"h.r\";\n",
             {{"a.translateX", x}, {"a.translateY", y}, {"a.translateZ", z}});
}

TEST(MayaConstraints, AimSceneUpIsTheWorldYAxis) {
  // worldUpType scene in a scene without an upAxisScriptNode: up (0, 1, 0). Aim X at +Z: B has
  // rows (0, 0, 1), (0, 1, 0), (-1, 0, 0), which is Ry(-90).
  Rig r = aimAt("  setAttr \".wut\" 0;\n", 0, 0, 5);
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.rotateX"), 0, 1e-4);
  EXPECT_NEAR(r.at("h.rotateY"), -90, 1e-3);
  EXPECT_NEAR(r.at("h.rotateZ"), 0, 1e-4);
}

TEST(MayaConstraints, AimNoneIsTheGreatCircleRotation) {
  // worldUpType none, aim X at +Y: the least rotation X -> Y is Rz(90). worldUpType vector with
  // wu (0, 0, 1) would twist Y toward Z instead: B rows (0, 1, 0), (0, 0, 1), (1, 0, 0).
  Rig r = aimAt("  setAttr \".wut\" 4;\n", 0, 5, 0);
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.rotateX"), 0, 1e-4);
  EXPECT_NEAR(r.at("h.rotateY"), 0, 1e-4);
  EXPECT_NEAR(r.at("h.rotateZ"), 90, 1e-3);
}

TEST(MayaConstraints, AimAtATargetOnTheUpVectorIsFinite) {
  // Target on +Y, the up (0, 1, 0) along it: the second row is the first axis along which d' =
  // (0, 1, 0) has less than 0.6, X. B rows (0, 1, 0), (1, 0, 0), (0, 0, -1) = Rx(180) Rz(90):
  // xyz ry = asin(-B02) = 0, rx = atan2(B12, B22) = +-180, rz = atan2(B01, B00) = 90.
  Rig r = aimAt("  setAttr \".wut\" 3;\n", 0, 5, 0);
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(std::fabs(r.at("h.rotateX")), 180, 1e-3);
  EXPECT_NEAR(r.at("h.rotateY"), 0, 1e-4);
  EXPECT_NEAR(r.at("h.rotateZ"), 90, 1e-3);
  // The target at the pivot: d is the aimVector (1, 0, 0) itself, up (0, 1, 0): B = I.
  Rig pivot = aimAt("  setAttr \".wut\" 3;\n", 0, 0, 0);
  ASSERT_TRUE(pivot.ok) << pivot.err.str();
  for (const char *c : {"h.rotateX", "h.rotateY", "h.rotateZ"})
    EXPECT_NEAR(pivot.at(c), 0, 1e-4) << c;
}

TEST(MayaConstraints, OrientAverageIsTheNormalizedQuaternionSum) {
  // interpType Average (unset: the default), Rz(0) weight 1 and Rz(120) weight 2: (0, 0, 0, 1) +
  // 2 (0, 0, sin 60, cos 60) has angle 2 atan(2 sin 60 / (1 + 2 cos 60)) = 2 atan(0.8660254) =
  // 81.786789 degrees (the slerp by 2/3 gives 80).
  Rig r = twoTargets("orientConstraint", "oc", "2", "rz", "trz", "crz", "rz", {{"a.rotateZ", 0.0f}, {"b.rotateZ", 120.0f}});
  ASSERT_TRUE(r.ok) << r.err.str();
  EXPECT_NEAR(r.at("h.rotateZ"), 81.786789, 1e-3);
}

TEST(MayaConstraints, TheRestPositionHoldsWhereTheWeightsSumToZero) {
  // A pointConstraint with .erp on and rst (1, 2, 3), its one target at (4, 0, 0) weighted by
  // d.tx: 0.25 follows the target (a weighted mean of one point), 0 holds the rest.
  const std::string scene = constraint("pointConstraint", "pc", {"w0"}) +
                            "  setAttr \".erp\" yes;\n  setAttr \".rst\" -type \"double3\" 1 2 3;\n" +
                            "createNode transform -n \"a\";\n" + target("pc", 0, "a", "w0", {{"t", "tt"}}) +
                            "connectAttr \"d.tx\" \"pc.w0\";\nconnectAttr \"pc.ct\" \"h.t\";\n";
  for (float w : {0.25f, 0.0f}) {
    Rig r(scene, {{"a.translateX", 4.0f}, {"a.translateY", 0.0f}, {"a.translateZ", 0.0f}, {"d.translateX", w}});
    ASSERT_TRUE(r.ok) << r.err.str();
    EXPECT_NEAR(r.at("h.translateX"), w == 0 ? 1 : 4, 1e-5) << w;
    EXPECT_NEAR(r.at("h.translateY"), w == 0 ? 2 : 0, 1e-5) << w;
    EXPECT_NEAR(r.at("h.translateZ"), w == 0 ? 3 : 0, 1e-5) << w;
  }
  // A scaleConstraint whose constant weight is 0: its restScale, unset, is (1, 1, 1).
  Rig s(constraint("scaleConstraint", "sc", {"w0"}) + "  setAttr \".erp\" yes;\n  setAttr \".w0\" 0;\n" +
            "createNode transform -n \"a\";\n" + target("sc", 0, "a", "w0", {{"s", "ts"}}) +
            "connectAttr \"sc.cs\" \"h.s\";\n",
        {});
  ASSERT_TRUE(s.ok) << s.err.str();
  for (const char *c : {"h.scaleX", "h.scaleY", "h.scaleZ"})
    EXPECT_NEAR(s.at(c), 1, 1e-6) << c;
}

} // namespace
