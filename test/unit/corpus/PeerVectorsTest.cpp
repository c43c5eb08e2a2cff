//===- PeerVectorsTest.cpp - the peer engines' test vectors -----------------===//
//
// ../shared/corpus/peer-vectors/vectors.jsonl holds 8020 expressions from the
// test suites of muparser and ExprTk, translated into the Maya subset, each
// with its inputs and the value the peer (and MEL's typing rules) expect.
// Every one must compile and evaluate to that value at every optimization
// level. The suite is optional: it is skipped where ../shared is absent
// (set RIGC_SHARED_DIR to point elsewhere), and copies none of the data.
//
// Tolerance: rigc evaluates in float32, the expected values are exact (double).
// Each vector's own float32 error bound is computed from its unoptimized IR by
// running error analysis (test/support/ErrorBound.h); a result passes when it
// is within twice that bound (plus 1e-12 relative) of the expected value, so a
// well-conditioned expression is held to a few ulps and one with cancellation
// only to what float32 can deliver. Vectors whose literals or inputs lie
// outside float32's range (1.8e308) cannot be represented by the runtime at
// all (rigc refuses such a literal with an error); they are counted and
// reported, not compared.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "ir/Interpreter.h"
#include "test/support/ErrorBound.h"
#include "test/support/RunPipeline.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

std::filesystem::path sharedDir() {
  if (const char *env = std::getenv("RIGC_SHARED_DIR"))
    return env;
  return std::filesystem::path(RIGC_SOURCE_DIR) / ".." / "shared";
}

struct Vector {
  std::string source, ixp;
  std::vector<float> inputs;
  std::vector<double> exactInputs;
  double expected = 0;
};

std::vector<Vector> loadVectors(const std::filesystem::path &file) {
  std::vector<Vector> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty())
      continue;
    auto j = nlohmann::json::parse(line);
    Vector v;
    v.source = j.at("source").get<std::string>();
    v.ixp = j.at("ixp").get<std::string>();
    v.expected = j.at("expected").get<double>();
    for (const auto &x : j.at("inputs")) {
      v.inputs.push_back(x.get<float>());
      v.exactInputs.push_back(x.get<double>());
    }
    out.push_back(std::move(v));
  }
  return out;
}

bool close(double got, double expected, double bound) {
  if (std::isnan(expected))
    return std::isnan(got);
  if (std::isinf(expected))
    return got == expected;
  return std::fabs(got - expected) <= 2 * bound + 1e-12 * std::max(1.0, std::fabs(expected));
}

void runAtLevel(int level) {
  auto file = sharedDir() / "corpus" / "peer-vectors" / "vectors.jsonl";
  if (!std::filesystem::exists(file))
    GTEST_SKIP() << "no peer vectors at " << file;
  auto vectors = loadVectors(file);
  ASSERT_GT(vectors.size(), 8000u);
  unsigned failed = 0, outOfRange = 0, passed = 0, loose = 0;
  for (const Vector &v : vectors) {
    rigc::ir::Module m;
    std::string errors;
    if (!rigc::frontend::compileInternalText(v.ixp, m, &errors)) {
      // A literal float32 cannot hold (DBL_MAX) is refused by the lexer with
      // a located error: such a vector is outside the runtime's range.
      if (errors.find("is out of range: the largest float32 is") != std::string::npos) {
        ++outOfRange;
        continue;
      }
      ADD_FAILURE() << v.source << ": does not compile: " << v.ixp << "\n" << errors;
      if (++failed > 20)
        break;
      continue;
    }
    auto bound = rigc::testing::evaluateWithErrorBound(m.functions[0], v.exactInputs);
    ASSERT_EQ(bound.size(), 1u) << v.ixp;
    if (bound[0].outOfFloatRange) {
      ++outOfRange;
      continue;
    }
    std::string passErrors;
    ASSERT_TRUE(rigc::testing::runLevel(m, level, passErrors)) << passErrors;
    auto out = rigc::ir::interpret(m.functions[0], v.inputs);
    ASSERT_EQ(out.size(), 1u) << v.ixp;
    // A result that is off by more than 1% and passes only because its bound
    // is that wide would make the comparison meaningless. (Wide bounds are
    // common where they do not matter: `x == x` has a bound of 2, since
    // first-order analysis cannot see that both sides err alike.)
    if (std::fabs(out[0] - v.expected) > 0.01 * std::max(1.0, std::fabs(v.expected)))
      ++loose;
    if (close(out[0], v.expected, bound[0].error)) {
      ++passed;
    } else {
      ADD_FAILURE() << v.source << " at -O" << level << ": " << v.ixp << "\n  got "
                    << out[0] << ", expected " << v.expected << ", float32 error bound "
                    << bound[0].error;
      if (++failed > 20)
        break;
    }
  }
  std::cout << "peer vectors at -O" << level << ": " << passed << " passed, " << failed
            << " failed, " << outOfRange << " outside float32's range (not compared), " << loose
            << " off by more than 1% within a wide bound\n";
  EXPECT_EQ(failed, 0u);
  // Only the handful of DBL_MAX literals may be set aside.
  EXPECT_LT(outOfRange, 10u);
  // The bound must stay a real constraint, not a blanket excuse.
  EXPECT_EQ(loose, 0u);
}

TEST(PeerVectors, O0) { runAtLevel(0); }
TEST(PeerVectors, O1) { runAtLevel(1); }
TEST(PeerVectors, O2) { runAtLevel(2); }

} // namespace
