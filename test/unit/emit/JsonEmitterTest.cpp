//===- JsonEmitterTest.cpp - --emit=json on the seed's examples -------------===//
//
// The bytecode expected for A and B is the slide "Example Output" byte for
// byte (READING.md); constants and compiled forms are the slides' too.
//
//===----------------------------------------------------------------------===//
#include "backend/JsonEmitter.h"
#include "SeedExamples.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

using namespace rigc;
using namespace rigc::backend;
using nlohmann::json;

namespace {

bool emit(const ir::Module &m, std::string &text, std::string &diagnostics) {
  SourceManager sm;
  std::ostringstream os, diagText;
  DiagnosticEngine diag(sm, diagText);
  bool ok = emitJson(m, os, diag);
  text = os.str();
  diagnostics = diagText.str();
  return ok;
}

} // namespace

TEST(JsonEmitter, SeedExamplesAsOnTheSlide) {
  ir::Module m;
  m.functions.push_back(emittest::seedExampleA());
  m.functions.push_back(emittest::seedExampleB());
  std::string text, diagnostics;
  ASSERT_TRUE(emit(m, text, diagnostics)) << diagnostics;
  json rig = json::parse(text);
  ASSERT_EQ(rig["expressions"].size(), 2u);

  const json &a = rig["expressions"][0];
  EXPECT_EQ(a["expression"], "RightShoulderTop_AUTO_translateX");
  EXPECT_EQ(a["outputIndex"], 0);
  EXPECT_EQ(a["source"], emittest::seedExampleA().source);
  EXPECT_EQ(a["output"], "RightShoulderTop_AUTO.translateX");
  EXPECT_EQ(a["inputs"], (json{"RightShoulder.rotateY", "RightShoulder.rotateZ", "RightArm.rotateX",
                               "RightArm.rotateZ"}));
  EXPECT_EQ(a["init"], 0.0);
  EXPECT_EQ(a["compiled"],
            "madd(.i[3], .c[0], madd(.i[2], .c[1], madd(.i[1], .c[2], madd(.i[0], .c[3], .c[4]))))");
  EXPECT_EQ(a["bytecode"], (json{4, 35, 16, 4, 34, 17, 4, 33, 18, 4, 32, 19, 20}));
  EXPECT_EQ(a["instructions"], 4);
  ASSERT_EQ(a["constants"].size(), 5u);
  EXPECT_EQ(a["constants"][0].get<double>(), 0.05);  // the shortest spelling, not 0.0500000007
  EXPECT_EQ(static_cast<float>(a["constants"][2].get<double>()), 1.0f / 30);
  EXPECT_EQ(a["constants"][4].get<double>(), -12.0);

  const json &b = rig["expressions"][1];
  EXPECT_EQ(b["compiled"],
            "select(cmplt(.i[0], .c[0]), madd(.i[2], .c[1], madd(.i[0], .c[2], mul(.i[1], .c[3]))), "
            "madd(.i[2], .c[1], madd(.i[0], .c[4], mul(.i[1], .c[3]))))");
  EXPECT_EQ(b["bytecode"], (json{51, 32, 16, 4, 34, 17, 4, 32, 18, 2, 33, 19, 4, 34, 17, 4, 32, 20,
                                 2, 33, 19}));
  EXPECT_EQ(b["constants"], (json{0.0, -0.025, -0.2, -0.33333334, 0.33333334}));
  EXPECT_EQ(b["instructions"], 8);  // select, cmplt, 2 x (madd, madd, mul)

  const json &totals = rig["totals"];
  EXPECT_EQ(totals["expressions"], 2);
  EXPECT_EQ(totals["instructions"], 12);
  EXPECT_EQ(totals["constants"], 10);
  EXPECT_EQ(totals["bytes"], 13 + 21);
  EXPECT_EQ(totals["averageCodeLength"], 17.0);
  EXPECT_EQ(totals["maxCodeLength"], 21);
}

TEST(JsonEmitter, KeyOrderIsFixed) {
  ir::Module m;
  m.functions.push_back(emittest::seedExampleC());
  std::string text, diagnostics;
  ASSERT_TRUE(emit(m, text, diagnostics)) << diagnostics;
  const char *keys[] = {"\"expressions\"", "\"expression\"", "\"outputIndex\"", "\"source\"",
                        "\"output\"", "\"inputs\"", "\"init\"", "\"constants\"", "\"compiled\"",
                        "\"instructions\"", "\"bytecode\"", "\"totals\"", "\"averageCodeLength\"",
                        "\"maxCodeLength\""};
  size_t at = 0;
  for (const char *key : keys) {
    size_t next = text.find(key, at);
    ASSERT_NE(next, std::string::npos) << key << " missing or out of order";
    at = next;
  }
  // C by READING.md's encoding: 0x32 compare-and-select >=, .i[0] 0x20, .c[0]
  // 0x10, madd 4, sub 1, .i[0], .c[0], .c[1] 0x11, mul 2, .i[1] 0x21, .c[2]
  // 0x12, mul, .i[1], .c[2]; arrays of numbers stay on one line.
  EXPECT_NE(text.find("\"bytecode\": [50, 32, 16, 4, 1, 32, 16, 17, 2, 33, 18, 2, 33, 18]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"constants\": [25.0, 0.25, -0.016666668]"), std::string::npos) << text;
  std::string again;
  ASSERT_TRUE(emit(m, again, diagnostics));
  EXPECT_EQ(text, again);
}

TEST(JsonEmitter, DependencyOrderAndMultipleOutputs) {
  ir::Module m;
  ir::Function follow;
  follow.name = "Follow";
  follow.inputs = {{"Knee_AUTO.rotateX"}};
  ir::FunctionBuilder b(follow);
  ir::ValueId in = b.input(0);
  follow.outputs = {{"Follow.x", 2.5f, b.op(ir::Op::Neg, {in})}, {"Follow.y", -1.0f, in}};
  m.functions.push_back(follow);
  m.functions.push_back(emittest::seedExampleC());
  std::string text, diagnostics;
  ASSERT_TRUE(emit(m, text, diagnostics)) << diagnostics;
  json rig = json::parse(text);
  ASSERT_EQ(rig["expressions"].size(), 3u);
  EXPECT_EQ(rig["expressions"][0]["expression"], "Branching");  // Follow reads its output
  EXPECT_EQ(rig["expressions"][1]["output"], "Follow.x");
  EXPECT_EQ(rig["expressions"][1]["init"], 2.5);
  EXPECT_EQ(rig["expressions"][1]["compiled"], "neg(.i[0])");
  EXPECT_EQ(rig["expressions"][2]["outputIndex"], 1);
  EXPECT_EQ(rig["expressions"][2]["compiled"], ".i[0]");
  EXPECT_EQ(rig["expressions"][2]["instructions"], 0);
  EXPECT_EQ(rig["totals"]["expressions"], 3);
}

TEST(JsonEmitter, NonFiniteConstantsAreStrings) {
  ir::Function f;
  f.name = "edges";
  ir::FunctionBuilder b(f);
  f.outputs = {{"o", 0, b.op(ir::Op::Add, {b.constant(INFINITY), b.constant(-0.0f)})}};
  ir::Module m;
  m.functions.push_back(f);
  std::string text, diagnostics;
  ASSERT_TRUE(emit(m, text, diagnostics)) << diagnostics;
  json rig = json::parse(text);
  EXPECT_EQ(rig["expressions"][0]["constants"][0], "inf");
  EXPECT_TRUE(std::signbit(rig["expressions"][0]["constants"][1].get<double>()));
}

TEST(JsonEmitter, ErrorsWriteNothing) {
  ir::Module m;
  ir::Function f;
  f.name = "broken";
  f.outputs = {{"o", 0, ir::kNoValue}};
  m.functions.push_back(f);
  std::string text, diagnostics;
  EXPECT_FALSE(emit(m, text, diagnostics));
  EXPECT_TRUE(text.empty());
  EXPECT_NE(diagnostics.find("error:"), std::string::npos) << diagnostics;
}

TEST(JsonEmitter, ANameThatIsNotUtf8CannotMakeItThrow) {
  // The readers and loaders keep such names out, but the writer must not
  // depend on it: nlohmann's dump() would throw type_error.316. A byte that is
  // not UTF-8 is written as U+FFFD.
  ir::Module m;
  m.functions.push_back(emittest::seedExampleA());
  m.functions.back().outputs[0].plug = "Bad\xFF.translateX";
  std::string text, diagnostics;
  ASSERT_NO_THROW(ASSERT_TRUE(emit(m, text, diagnostics)) << diagnostics);
  EXPECT_EQ(json::parse(text)["expressions"][0]["output"], "Bad\xEF\xBF\xBD.translateX");
}

// An expression with several outputs gives one record per output, the text only in the first:
// repeated per output it made the JSON of an expression with n outputs n times its source.
TEST(JsonEmitter, SourceOncePerExpression) {
  ir::Function f;
  f.name = "pair";
  f.source = ".O[0] = .I[0] * 2; .O[1] = .I[0] + 1;";
  f.inputs = {{"A.tx"}};
  ir::FunctionBuilder b(f);
  ir::ValueId x = b.input(0);
  f.outputs = {{"B.tx", 0.0f, b.op(ir::Op::Mul, {x, b.constant(2.0f)})},
               {"B.ty", 0.0f, b.op(ir::Op::Add, {x, b.constant(1.0f)})}};
  ir::Module m;
  m.functions.push_back(f);
  std::string text, diagnostics;
  ASSERT_TRUE(emit(m, text, diagnostics)) << diagnostics;
  json rig = json::parse(text);
  ASSERT_EQ(rig["expressions"].size(), 2u);
  EXPECT_EQ(rig["expressions"][0]["source"], f.source);
  EXPECT_FALSE(rig["expressions"][1].contains("source"));
  EXPECT_EQ(rig["expressions"][1]["expression"], "pair");
  EXPECT_EQ(rig["expressions"][1]["compiled"], "add(.i[0], .c[0])");
}
