//===- NameFilterTest.cpp - the globs of --filter ---------------------------===//
// Expected answers worked by hand from the rules in support/NameFilter.h.
#include "support/NameFilter.h"

#include <gtest/gtest.h>

using rigc::globMatches;
using rigc::NameFilter;

TEST(Glob, StarQuestionMarkAndSets) {
  EXPECT_TRUE(globMatches("seedA", "seedA"));
  EXPECT_FALSE(globMatches("seed", "seedA")); // the whole name
  EXPECT_TRUE(globMatches("*", ""));
  EXPECT_TRUE(globMatches("seed*", "seed"));
  EXPECT_TRUE(globMatches("*.translateX", "L_Elbow_AUTO.translateX"));
  EXPECT_FALSE(globMatches("*.translateX", "L_Elbow_AUTO.translateY"));
  EXPECT_TRUE(globMatches("L_*_AUTO*", "L_Elbow_AUTO.tx"));
  EXPECT_TRUE(globMatches("a*b*c", "aXbYbZc"));
  EXPECT_FALSE(globMatches("a*b*c", "aXbYbZ"));
  EXPECT_TRUE(globMatches("seed?", "seedB"));
  EXPECT_FALSE(globMatches("seed?", "seed"));
  EXPECT_TRUE(globMatches("seed[AC]", "seedC"));
  EXPECT_FALSE(globMatches("seed[AC]", "seedB"));
  EXPECT_TRUE(globMatches("seed[!AC]", "seedB"));
  EXPECT_TRUE(globMatches("seed[^AC]", "seedB"));
  EXPECT_TRUE(globMatches("n[0-9][0-9]", "n42"));
  EXPECT_FALSE(globMatches("n[0-9]", "nx"));
  EXPECT_TRUE(globMatches("[]]", "]"));     // ']' first in a set is literal
  EXPECT_TRUE(globMatches("a[b", "a[b"));   // an unclosed '[' is literal
  EXPECT_TRUE(globMatches("x\\*", "x*"));   // '\' makes the next character literal
  EXPECT_FALSE(globMatches("x\\*", "xy"));
  EXPECT_TRUE(globMatches("in[[]0]", "in[0]"));
}

TEST(Glob, LongNamesStayFast) {
  // The greedy match with one backtrack point: no exponential blow-up.
  std::string name(20000, 'a');
  EXPECT_FALSE(globMatches("*a*a*a*a*a*a*a*b", name));
}

TEST(NameFilter, CommasSeparateGlobsAndEmptyMatchesAll) {
  NameFilter none;
  EXPECT_TRUE(none.empty());
  EXPECT_TRUE(none.matches("anything"));
  NameFilter f;
  std::string error;
  ASSERT_TRUE(f.parse("seedA,,*.ty", error));
  EXPECT_EQ(f.globs().size(), 2u);
  EXPECT_TRUE(f.matches("seedA"));
  EXPECT_TRUE(f.matches("B.ty"));
  EXPECT_FALSE(f.matches("seedB"));
  EXPECT_TRUE(f.matchesAny("seedB", {"A.tx", "C.ty"}));
  EXPECT_FALSE(f.matchesAny("seedB", {"A.tx"}));
  EXPECT_FALSE(f.parse(",", error));
  EXPECT_NE(error.find("at least one glob"), std::string::npos);
}
