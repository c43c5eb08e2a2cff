//===- PeerVectorsTest.cpp - the peer engines' test vectors -----------------===//
//
// ../shared/corpus/peer-vectors/vectors.jsonl holds 8020 expressions from the
// test suites of muparser and ExprTk, translated into the Maya subset, each
// with its inputs and the value the peer (and MEL's typing rules) expect.
// Every one must compile and evaluate to that value at every optimization
// level. The suite is optional: it is skipped where ../shared is absent
// (set RIGC_SHARED_DIR to point elsewhere), and copies none of the data.
//
// Tolerance: rigc evaluates in float32, the expected values were computed in
// double. A vector passes when |got - expected| <= 1e-5 * scale + 1e-6, where
// scale is the largest magnitude among the expected value, the inputs and the
// literals of the expression: float32 keeps about 7 significant digits of the
// largest quantity an expression handles, so cancellation between large terms
// can leave an absolute error of that order and no less.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "ir/Interpreter.h"
#if __has_include("passes/PassManager.h")
#include "passes/PassManager.h"
#define RIGC_HAVE_PASSES 1
#endif

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

namespace {

std::filesystem::path sharedDir() {
  if (const char *env = std::getenv("RIGC_SHARED_DIR"))
    return env;
  return std::filesystem::path(RIGC_SOURCE_DIR) / ".." / "shared";
}

struct Vector {
  std::string source, ixp;
  std::vector<float> inputs;
  double expected = 0;
  double scale = 1;
};

std::vector<Vector> loadVectors(const std::filesystem::path &file) {
  std::vector<Vector> out;
  std::ifstream in(file);
  std::string line;
  static const std::regex literal(R"((\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  while (std::getline(in, line)) {
    if (line.empty())
      continue;
    auto j = nlohmann::json::parse(line);
    Vector v;
    v.source = j.at("source").get<std::string>();
    v.ixp = j.at("ixp").get<std::string>();
    v.expected = j.at("expected").get<double>();
    v.scale = std::max(1.0, std::fabs(v.expected));
    for (const auto &x : j.at("inputs")) {
      v.inputs.push_back(x.get<float>());
      v.scale = std::max(v.scale, std::fabs(x.get<double>()));
    }
    for (std::sregex_iterator it(v.ixp.begin(), v.ixp.end(), literal), end; it != end; ++it)
      v.scale = std::max(v.scale, std::fabs(std::strtod(it->str().c_str(), nullptr)));
    out.push_back(std::move(v));
  }
  return out;
}

bool close(double got, double expected, double scale) {
  if (std::isnan(expected))
    return std::isnan(got);
  if (std::isinf(expected))
    return got == expected;
  return std::fabs(got - expected) <= 1e-5 * scale + 1e-6;
}

void runAtLevel(int level) {
  auto file = sharedDir() / "corpus" / "peer-vectors" / "vectors.jsonl";
  if (!std::filesystem::exists(file))
    GTEST_SKIP() << "no peer vectors at " << file;
  auto vectors = loadVectors(file);
  ASSERT_GT(vectors.size(), 8000u);
  unsigned failed = 0;
  for (const Vector &v : vectors) {
    rigc::ir::Module m;
    std::string errors;
    if (!rigc::frontend::compileInternalText(v.ixp, m, &errors)) {
      ADD_FAILURE() << v.source << ": does not compile: " << v.ixp << "\n" << errors;
      if (++failed > 20)
        break;
      continue;
    }
#ifdef RIGC_HAVE_PASSES
    std::string passErrors;
    ASSERT_TRUE(rigc::passes::runPipelineForTest(m, level, passErrors)) << passErrors;
#else
    if (level != 0)
      GTEST_SKIP() << "no pass manager in this build";
#endif
    auto out = rigc::ir::interpret(m.functions[0], v.inputs);
    ASSERT_EQ(out.size(), 1u) << v.ixp;
    if (!close(out[0], v.expected, v.scale)) {
      ADD_FAILURE() << v.source << " at -O" << level << ": " << v.ixp << "\n  got "
                    << out[0] << ", expected " << v.expected;
      if (++failed > 20)
        break;
    }
  }
  EXPECT_EQ(failed, 0u);
}

TEST(PeerVectors, O0) { runAtLevel(0); }
TEST(PeerVectors, O1) { runAtLevel(1); }
TEST(PeerVectors, O2) { runAtLevel(2); }

} // namespace
