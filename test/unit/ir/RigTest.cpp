// Rig helpers: dependency order, duplicate writers, cycles, external inputs
// and whole-rig evaluation, on small modules parsed from text.
#include "IRTestUtil.h"
#include "ir/Rig.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace rigc;
using namespace rigc::ir;
using namespace rigc::ir::test;

namespace {
/// A module plus a diagnostics sink that outlives it (locations point here).
struct Rig {
  SourceManager sm;
  std::ostringstream os;
  DiagnosticEngine diag{sm, os};
  Module m;
  explicit Rig(const std::string &text) {
    uint32_t id = sm.addBuffer("rig.rir", text);
    std::ostringstream parseErrors;
    DiagnosticEngine parseDiag(sm, parseErrors);
    EXPECT_TRUE(parseModule(id, sm, parseDiag, m)) << parseErrors.str();
  }
};

/// `@name` reads `in` plugs and writes one output = sum of its inputs + bias.
std::string expr(const std::string &name, std::vector<std::string> in, const std::string &out,
                 float bias = 0) {
  std::string s = "expr @" + name + "(";
  for (size_t i = 0; i < in.size(); ++i)
    s += (i ? ", \"" : "\"") + in[i] + "\"";
  s += ") -> (\"" + out + "\" init 0) {\n  %b = const " + std::to_string(bias) + "\n";
  std::string acc = "%b";
  for (size_t i = 0; i < in.size(); ++i) {
    s += "  %i" + std::to_string(i) + " = input " + std::to_string(i) + "\n";
    s += "  %s" + std::to_string(i) + " = add " + acc + ", %i" + std::to_string(i) + "\n";
    acc = "%s" + std::to_string(i);
  }
  return s + "  output 0, " + acc + "\n}\n";
}
} // namespace

TEST(Rig, OrderPutsWritersFirstAndKeepsFileOrderOtherwise) {
  // 0 reads what 2 writes; 1 is independent; 3 reads 0's output.
  Rig r(expr("A_tx", {"B.ty"}, "A.tx") + expr("C_tz", {"Root.rx"}, "C.tz") +
        expr("B_ty", {"Root.ry"}, "B.ty") + expr("D_rx", {"A.tx", "C.tz"}, "D.rx"));
  std::vector<size_t> order;
  ASSERT_TRUE(orderByDependency(r.m, order, r.diag)) << r.os.str();
  // Ready at start: 1 and 2 (smallest first: 1), then 2 releases 0, then 3.
  EXPECT_EQ(order, (std::vector<size_t>{1, 2, 0, 3}));
  Rig independent(expr("x", {"p"}, "X.a") + expr("y", {"q"}, "Y.a") + expr("z", {}, "Z.a"));
  ASSERT_TRUE(orderByDependency(independent.m, order, independent.diag));
  EXPECT_EQ(order, (std::vector<size_t>{0, 1, 2}));
}

TEST(Rig, PlugWrittenTwiceIsAnError) {
  Rig r(expr("f", {}, "A.tx") + expr("g", {}, "A.tx"));
  std::vector<size_t> order;
  EXPECT_FALSE(orderByDependency(r.m, order, r.diag));
  EXPECT_NE(r.os.str().find("rig.rir:5:1: error: plug 'A.tx' is written by both '@f' and '@g'"),
            std::string::npos)
      << r.os.str();
  Rig same("expr @h() -> (\"A.tx\" init 0, \"A.tx\" init 1) {\n}\n");
  EXPECT_FALSE(orderByDependency(same.m, order, same.diag));
  EXPECT_NE(same.os.str().find("plug 'A.tx' is written twice by '@h'"), std::string::npos);
}

TEST(Rig, CyclesNameTheirPlugs) {
  std::vector<size_t> order;
  Rig two(expr("f", {"B.ty"}, "A.tx") + expr("g", {"A.tx"}, "B.ty"));
  EXPECT_FALSE(orderByDependency(two.m, order, two.diag));
  EXPECT_NE(two.os.str().find(
                "error: dependency cycle: A.tx -> B.ty -> A.tx (expressions '@f', '@g')"),
            std::string::npos)
      << two.os.str();
  // Three functions, listed so the walk meets them out of order, plus a
  // bystander downstream of the cycle.
  Rig three(expr("down", {"P1.x"}, "Q.x") + expr("f1", {"P0.x"}, "P1.x") +
            expr("f0", {"P2.x"}, "P0.x") + expr("f2", {"P1.x"}, "P2.x"));
  EXPECT_FALSE(orderByDependency(three.m, order, three.diag));
  // Starts at the earliest function in the cycle (f1): f1 writes P1.x, read by
  // f2, which writes P2.x, read by f0, which writes P0.x, read by f1.
  EXPECT_NE(three.os.str().find("dependency cycle: P1.x -> P2.x -> P0.x -> P1.x "
                                "(expressions '@f1', '@f2', '@f0')"),
            std::string::npos)
      << three.os.str();
  Rig self(expr("s", {"S.x"}, "S.x"));
  EXPECT_FALSE(orderByDependency(self.m, order, self.diag));
  EXPECT_NE(self.os.str().find("dependency cycle: S.x -> S.x (expressions '@s')"),
            std::string::npos);
  EXPECT_TRUE(order.empty());
}

TEST(Rig, ExternalInputsAreSortedAndUnique) {
  Rig r(expr("f", {"Root.ry", "B.ty", "Arm.rz"}, "A.tx") + expr("g", {"Root.ry"}, "B.ty"));
  r.m.functions[1].inputs.push_back({""}); // unnamed: not an external plug
  EXPECT_EQ(externalInputs(r.m), (std::vector<std::string>{"Arm.rz", "Root.ry"}));
}

TEST(Rig, EvaluatesInDependencyOrder) {
  // D = A + C + 1, A = B + 10, B = Root.ry + 100, C = Root.rx
  Rig r(expr("A", {"B.ty"}, "A.tx", 10) + expr("C", {"Root.rx"}, "C.tz") +
        expr("B", {"Root.ry"}, "B.ty", 100) + expr("D", {"A.tx", "C.tz"}, "D.rx", 1));
  std::map<std::string, float> out;
  ASSERT_TRUE(evaluateRig(r.m, {{"Root.rx", 2}, {"Root.ry", 3}}, out, r.diag)) << r.os.str();
  // B = 103, A = 113, C = 2, D = 113 + 2 + 1 = 116
  EXPECT_EQ(out, (std::map<std::string, float>{{"A.tx", 113}, {"B.ty", 103}, {"C.tz", 2},
                                               {"D.rx", 116}}));
}

TEST(Rig, EvaluatorCallbackSeesOrderAndPlumbing) {
  Rig r(expr("A", {"B.ty"}, "A.tx") + expr("B", {"Root.ry"}, "B.ty"));
  std::vector<size_t> calls;
  std::map<std::string, float> out;
  ASSERT_TRUE(evaluateRig(r.m, {{"Root.ry", 4}}, out, r.diag,
                          [&](size_t fn, std::span<const float> in) {
                            calls.push_back(fn);
                            EXPECT_EQ(in.size(), 1u);
                            return std::vector<float>{in[0] * 2};
                          }));
  EXPECT_EQ(calls, (std::vector<size_t>{1, 0}));
  EXPECT_EQ(out, (std::map<std::string, float>{{"A.tx", 16}, {"B.ty", 8}}));
  // A callback returning the wrong number of values is an error, not UB.
  EXPECT_FALSE(evaluateRig(r.m, {{"Root.ry", 4}}, out, r.diag,
                           [](size_t, std::span<const float>) { return std::vector<float>{}; }));
  EXPECT_NE(r.os.str().find("gave 0 values for 1 outputs"), std::string::npos);
}

TEST(Rig, MissingAndUnnamedInputsAreErrors) {
  Rig r(expr("A", {"Root.ry", "Arm.rz"}, "A.tx") + "expr @B(\"\") -> (\"B.x\" init 0) {\n}\n");
  std::map<std::string, float> out;
  EXPECT_FALSE(evaluateRig(r.m, {{"Root.ry", 1}}, out, r.diag));
  std::string d = r.os.str();
  EXPECT_NE(d.find("rig.rir:1:1: error: missing input 'Arm.rz' (read by '@A')"), std::string::npos) << d;
  EXPECT_NE(d.find("error: input 0 of '@B' has no plug name"), std::string::npos) << d;
  EXPECT_EQ(r.diag.errorCount(), 2u);
  EXPECT_TRUE(out.empty());
}
