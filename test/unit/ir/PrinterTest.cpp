// Printer: the exact text for hand-built functions, and formatFloat's
// spellings and round trip.
#include "IRTestUtil.h"
#include "ir/Printer.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cstdlib>

using namespace rigc::ir;
using namespace rigc::ir::test;

TEST(Printer, SeedSlideExample) {
  // .O[0] = 10 + .I[0]/70 as the frontend lowers it before any pass.
  Function f;
  f.name = "LeftBack_AUTO_translateZ";
  f.inputs = {{"LeftShoulder.rotateX"}};
  FunctionBuilder b(f);
  ValueId x = b.input(0);
  ValueId c70 = b.constant(70);
  ValueId q = b.op(Op::Div, {x, c70});
  ValueId c10 = b.constant(10);
  ValueId sum = b.op(Op::Add, {c10, q});
  f.outputs.push_back({"LeftBack_AUTO.translateZ", 10.0f, sum});
  EXPECT_EQ(print(f),
            "expr @LeftBack_AUTO_translateZ(\"LeftShoulder.rotateX\") -> "
            "(\"LeftBack_AUTO.translateZ\" init 10) {\n"
            "  %0 = input 0\n"
            "  %1 = const 70\n"
            "  %2 = div %0, %1\n"
            "  %3 = const 10\n"
            "  %4 = add %3, %2\n"
            "  output 0, %4\n"
            "}\n");
}

TEST(Printer, SeveralOutputsEmptyPlugsEscapesAndModuleLayout) {
  Module m;
  Function f;
  f.name = "a";
  f.inputs = {{""}, {"we\"ird\\plug"}};
  FunctionBuilder b(f);
  ValueId i1 = b.input(1);
  ValueId c = b.constant(-0.5f);
  ValueId s = b.op(Op::Select, {i1, c, i1});
  ValueId h = b.op(Op::Hermite, {i1, c, s, c, i1});
  f.outputs.push_back({"A.tx", -12.0f, h});
  f.outputs.push_back({"", 0.25f, s});
  m.functions.push_back(f);
  Function g;
  g.name = "b c"; // not a bare name: printed quoted
  m.functions.push_back(g);
  EXPECT_EQ(print(m),
            "expr @a(\"\", \"we\\\"ird\\\\plug\") -> (\"A.tx\" init -12, \"\" init 0.25) {\n"
            "  %0 = input 1\n"
            "  %1 = const -0.5\n"
            "  %2 = select %0, %1, %0\n"
            "  %3 = hermite %0, %1, %2, %1, %0\n"
            "  output 0, %3\n"
            "  output 1, %2\n"
            "}\n"
            "\n"
            "expr @\"b c\"() -> () {\n"
            "}\n");
}

TEST(Printer, OutputWithoutValuePrintsNoLine) {
  Function f;
  f.name = "f";
  f.outputs.push_back({"X.ty", 3.0f, kNoValue});
  EXPECT_EQ(print(f), "expr @f() -> (\"X.ty\" init 3) {\n}\n");
}

TEST(FormatFloat, Spellings) {
  EXPECT_EQ(formatFloat(70.0f), "70");
  EXPECT_EQ(formatFloat(-12.0f), "-12");
  EXPECT_EQ(formatFloat(0.0f), "0");
  EXPECT_EQ(formatFloat(-0.0f), "-0");
  EXPECT_EQ(formatFloat(INFINITY), "inf");
  EXPECT_EQ(formatFloat(-INFINITY), "-inf");
  EXPECT_EQ(formatFloat(NAN), "nan");
  EXPECT_EQ(formatFloat(-NAN), "nan");
  EXPECT_EQ(formatFloat(0.1f), "0.1");
  EXPECT_EQ(formatFloat(0.05f), "0.05");
  EXPECT_EQ(formatFloat(0.25f), "0.25");
  EXPECT_EQ(formatFloat(-0.025f), "-0.025");
  // 1/3 needs 8 digits: 0.3333333 is 4.3e-8 away, more than half the float
  // spacing (2^-25 / 2 ~ 1.5e-8) near 1/3.
  EXPECT_EQ(formatFloat(1.0f / 3.0f), "0.33333334");
  EXPECT_EQ(formatFloat(16777216.0f), "16777216");
  EXPECT_EQ(formatFloat(1e15f), "1000000000000000");  // 1e15 is exact in float
  EXPECT_EQ(formatFloat(1e20f), "1e20");
  EXPECT_EQ(formatFloat(0.00001f), "0.00001");
  EXPECT_EQ(formatFloat(0.000001f), "1e-6");
  EXPECT_EQ(formatFloat(FLT_MAX), "3.4028235e38");
  EXPECT_EQ(formatFloat(FLT_MIN), "1.1754944e-38");
  EXPECT_EQ(formatFloat(floatFromBits(1)), "1e-45"); // smallest subnormal, 1.4e-45
  EXPECT_EQ(formatFloat(1.5e3f), "1500");
}

static void expectRoundTrip(float v) {
  std::string s = formatFloat(v);
  float back = std::strtof(s.c_str(), nullptr);
  if (std::isnan(v)) {
    EXPECT_TRUE(std::isnan(back)) << s;
    return;
  }
  EXPECT_EQ(bitsOf(back), bitsOf(v)) << s;
  // No shorter precision would do: dropping a significant digit (by
  // re-rendering with one fewer) must not read back the same.
  std::string mantissa = s.substr(0, s.find('e'));
  size_t digits = 0;
  bool leading = true;
  for (char c : mantissa)
    if (c >= '0' && c <= '9') {
      if (c != '0')
        leading = false;
      if (!leading)
        ++digits;
    }
  if (digits > 1 && std::isfinite(v) && v != 0.0f && s.find('e') == std::string::npos &&
      s.find('.') != std::string::npos) {
    char buf[400];
    std::snprintf(buf, sizeof buf, "%.*g", static_cast<int>(digits) - 1, static_cast<double>(v));
    EXPECT_NE(bitsOf(std::strtof(buf, nullptr)), bitsOf(v)) << s << " vs " << buf;
  }
}

TEST(FormatFloat, RoundTripsSpecialValues) {
  for (float v : {0.1f, 1.0f / 3.0f, -0.0f, 0.0f, INFINITY, -INFINITY, NAN, FLT_MAX, -FLT_MAX,
                  FLT_MIN, FLT_TRUE_MIN, floatFromBits(0x007fffff), floatFromBits(0x00012345),
                  0.033333335f, -0.016666667f, 57.29578f, 0.017453292f, 1e-7f, 123456.7f})
    expectRoundTrip(v);
}

TEST(FormatFloat, RoundTripsRandomBitPatterns) {
  std::mt19937 rng(1234);
  for (int i = 0; i < 200000; ++i)
    expectRoundTrip(floatFromBits(static_cast<uint32_t>(rng())));
  // Every subnormal exponent range and the boundary to normals.
  for (uint32_t bits = 1; bits < 0x00800000u; bits = bits * 3 + 1)
    expectRoundTrip(floatFromBits(bits));
}
