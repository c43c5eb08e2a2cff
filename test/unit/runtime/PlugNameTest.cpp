// rigc/PlugName.h: the one spelling of a plug (canonicalPlugName), the units
// of transform attributes, and Program::findPlug finding either spelling.
#include "rigc/PlugName.h"

#include "backend/RigFile.h"
#include "frontend/Frontend.h"
#include "rigc/Program.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace rigc;

namespace {

TEST(PlugName, ShortTransformAttributesBecomeLong) {
  EXPECT_EQ(canonicalPlugName("Tongue_M.rx"), "Tongue_M.rotateX");
  EXPECT_EQ(canonicalPlugName("|grp|ctrl.tx"), "|grp|ctrl.translateX");
  EXPECT_EQ(canonicalPlugName("ns:node.sz"), "ns:node.scaleZ");
  EXPECT_EQ(canonicalPlugName("node.v"), "node.visibility");
  EXPECT_EQ(canonicalPlugName("J.jox"), "J.jointOrientX");
  EXPECT_EQ(canonicalPlugName("J.shxy"), "J.shearXY");
  EXPECT_EQ(canonicalPlugName("J.rptz"), "J.rotatePivotTranslateZ");
}

TEST(PlugName, OtherNamesAreKeptAsWritten) {
  EXPECT_EQ(canonicalPlugName("node.rotateY"), "node.rotateY");
  EXPECT_EQ(canonicalPlugName("node.weight[3]"), "node.weight[3]");
  EXPECT_EQ(canonicalPlugName("node.custom_attr"), "node.custom_attr");
  EXPECT_EQ(canonicalPlugName("time"), "time");
  // `o` is not a transform attribute (it is `output` or `outTime` on other node types).
  EXPECT_EQ(canonicalPlugName("time1.o"), "time1.o");
  // Only the last component of a compound path is a transform attribute.
  EXPECT_EQ(canonicalPlugName("a.tx.b"), "a.tx.b");
  EXPECT_EQ(canonicalPlugName("a.b.tx"), "a.b.translateX");
  EXPECT_EQ(canonicalPlugName("a.tx[2]"), "a.translateX[2]");
}

TEST(PlugName, EveryRowIsOneAttribute) {
  // No short name is another row's long name, and each name appears once:
  // otherwise canonicalPlugName would depend on the order of the table.
  for (const TransformAttribute &a : kTransformAttributes) {
    unsigned rows = 0;
    for (const TransformAttribute &b : kTransformAttributes)
      rows += (b.shortName == a.shortName || b.longName == a.shortName) +
              (b.shortName == a.longName || b.longName == a.longName);
    EXPECT_EQ(rows, 2u) << a.shortName << " / " << a.longName;
    EXPECT_EQ(canonicalPlugName(std::string("n.") + std::string(a.shortName)),
              std::string("n.") + std::string(a.longName));
  }
}

TEST(PlugName, UnitsOfTransformAttributes) {
  EXPECT_EQ(plugUnit("A.rotateZ"), PlugUnit::Angle);
  EXPECT_EQ(plugUnit("A.rz"), PlugUnit::Angle);
  EXPECT_EQ(plugUnit("A.jointOrientY"), PlugUnit::Angle);
  EXPECT_EQ(plugUnit("A.translateX"), PlugUnit::Distance);
  EXPECT_EQ(plugUnit("A.scaleX"), PlugUnit::Unitless);
  EXPECT_EQ(plugUnit("A.elbowPush"), PlugUnit::Unknown);
  EXPECT_EQ(plugUnit("time"), PlugUnit::Unknown);
}

TEST(PlugName, FindPlugAcceptsEitherSpelling) {
  SourceManager sm;
  std::ostringstream err;
  DiagnosticEngine diag(sm, err);
  ir::Module m;
  ASSERT_TRUE(frontend::compileInternalText(".O[0] = .I[0] * 2;", m));
  m.functions[0].inputs[0].plug = "B.rotateZ";
  m.functions[0].outputs[0].plug = "A.translateX";
  for (bool names : {true, false}) {
    std::vector<uint8_t> bytes;
    backend::RigFileOptions options;
    options.plugNames = names;
    ASSERT_TRUE(backend::writeRigFile(m, bytes, diag, nullptr, options)) << err.str();
    Program p;
    ASSERT_TRUE(Program::load(bytes, p).ok());
    EXPECT_NE(p.findPlug("B.rotateZ"), Program::kNoPlug);
    EXPECT_EQ(p.findPlug("B.rz"), p.findPlug("B.rotateZ"));
    EXPECT_EQ(p.findPlug("A.tx"), p.findPlug("A.translateX"));
    EXPECT_NE(p.findPlug("A.tx"), p.findPlug("B.rz"));
    EXPECT_EQ(p.findPlug("A.ty"), Program::kNoPlug);
  }
}

} // namespace
