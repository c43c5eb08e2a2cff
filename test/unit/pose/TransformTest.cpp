// Channels -> matrix -> channels round trips for every rotate order, checked
// against matrices built independently here from Maya's definitions.
#include "rigc/Transform.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

using namespace rigc;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Independent reference: Maya's documented row-vector rotation matrices,
// written out element by element rather than through the runtime's helper.
Mat4 rx(double deg) {
  double a = deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  return {1, 0, 0, 0, 0, float(c), float(s), 0, 0, float(-s), float(c), 0, 0, 0, 0, 1};
}
Mat4 ry(double deg) {
  double a = deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  return {float(c), 0, float(-s), 0, 0, 1, 0, 0, float(s), 0, float(c), 0, 0, 0, 0, 1};
}
Mat4 rz(double deg) {
  double a = deg * kPi / 180, c = std::cos(a), s = std::sin(a);
  return {float(c), float(s), 0, 0, float(-s), float(c), 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Mat4 byOrder(const float r[3], RotateOrder o) {
  Mat4 x = rx(r[0]), y = ry(r[1]), z = rz(r[2]);
  switch (o) {
  case RotateOrder::XYZ: return multiply(multiply(x, y), z);
  case RotateOrder::YZX: return multiply(multiply(y, z), x);
  case RotateOrder::ZXY: return multiply(multiply(z, x), y);
  case RotateOrder::XZY: return multiply(multiply(x, z), y);
  case RotateOrder::YXZ: return multiply(multiply(y, x), z);
  case RotateOrder::ZYX: return multiply(multiply(z, y), x);
  }
  return identity();
}

void expectMatNear(const Mat4 &a, const Mat4 &b, float tol) {
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR(a[i], b[i], tol) << "element " << i;
}

const RotateOrder kOrders[] = {RotateOrder::XYZ, RotateOrder::YZX, RotateOrder::ZXY,
                               RotateOrder::XZY, RotateOrder::YXZ, RotateOrder::ZYX};

TEST(Transform, RotationOfAPointAboutZ) {
  // Rotating (1, 0, 0) by +90 degrees about Z gives (0, 1, 0) in Maya.
  float r[3] = {0, 0, 90};
  Mat4 m = rotationMatrix(r, RotateOrder::XYZ);
  EXPECT_NEAR(m[0], 0, 1e-6);
  EXPECT_NEAR(m[1], 1, 1e-6);
  EXPECT_NEAR(m[2], 0, 1e-6);
}

TEST(Transform, RotationMatchesIndependentReference) {
  float r[3] = {30, -50, 70};
  for (RotateOrder o : kOrders)
    expectMatNear(rotationMatrix(r, o), byOrder(r, o), 1e-6f);
}

TEST(Transform, ComposeIsScaleRotateOrientTranslate) {
  JointChannels c;
  c.translate[0] = 1; c.translate[1] = 2; c.translate[2] = 3;
  c.rotate[0] = 10; c.rotate[1] = 20; c.rotate[2] = 30;
  c.scale[0] = 2; c.scale[1] = 1; c.scale[2] = 0.5f;
  float jo[3] = {0, 0, 90};
  Mat4 s = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1};
  Mat4 t = identity();
  t[12] = 1; t[13] = 2; t[14] = 3;
  Mat4 expected = multiply(multiply(multiply(s, byOrder(c.rotate, RotateOrder::YZX)), rz(90)), t);
  expectMatNear(composeLocal(c, jo, RotateOrder::YZX), expected, 1e-5f);
}

TEST(Transform, RoundTripEveryOrder) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> angle(-89, 89), wide(-179, 179), len(-50, 50),
      sc(0.25f, 3.0f);
  for (RotateOrder o : kOrders) {
    for (int n = 0; n < 500; ++n) {
      JointChannels c;
      for (int i = 0; i < 3; ++i) {
        c.translate[i] = len(rng);
        c.scale[i] = sc(rng);
      }
      // The middle angle of the order stays inside (-90, 90), where Euler
      // angles are unique; the outer ones take any value.
      c.rotate[0] = wide(rng);
      c.rotate[1] = wide(rng);
      c.rotate[2] = wide(rng);
      float jo[3] = {angle(rng), angle(rng), angle(rng)};
      int middle[] = {1, 2, 0, 2, 0, 1};
      c.rotate[middle[static_cast<int>(o)]] = angle(rng);
      JointChannels back = decomposeLocal(composeLocal(c, jo, o), jo, o);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(back.translate[i], c.translate[i], 1e-5f);
        EXPECT_NEAR(back.scale[i], c.scale[i], 2e-5f * c.scale[i]);
        EXPECT_NEAR(back.rotate[i], c.rotate[i], 2e-3f) << "order " << int(o) << " axis " << i;
      }
    }
  }
}

TEST(Transform, NearGimbalReproducesTheMatrix) {
  // At and near a middle angle of +-90 the angles are not unique, but the
  // decomposed channels must still rebuild the same matrix.
  const float middles[] = {90, -90, 89.99f, -89.99f, 89.9f};
  int middle[] = {1, 2, 0, 2, 0, 1};
  for (RotateOrder o : kOrders) {
    for (float m : middles) {
      JointChannels c;
      c.rotate[0] = 25; c.rotate[1] = -40; c.rotate[2] = 60;
      c.rotate[middle[static_cast<int>(o)]] = m;
      float jo[3] = {0, 0, 0};
      Mat4 a = composeLocal(c, jo, o);
      Mat4 b = composeLocal(decomposeLocal(a, jo, o), jo, o);
      expectMatNear(a, b, 1e-6f);
    }
  }
}

namespace {
// The same reference rotations in double: row vectors, about X
// y' = y c - z s, z' = y s + z c (Maya's documented matrices).
using Rot = std::array<std::array<double, 3>, 3>;
Rot axisRotationD(int axis, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  Rot m{};
  switch (axis) {
  case 0: m = {{{1, 0, 0}, {0, c, s}, {0, -s, c}}}; break;
  case 1: m = {{{c, 0, -s}, {0, 1, 0}, {s, 0, c}}}; break;
  default: m = {{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}}; break;
  }
  return m;
}
Rot mulD(const Rot &a, const Rot &b) {
  Rot r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        r[i][j] += a[i][k] * b[k][j];
  return r;
}
/// R(order) of angles in radians, indexed by axis: the order's name read
/// left to right is the product's factors left to right.
Rot byOrderD(const double radians[3], RotateOrder o) {
  static constexpr int kAxes[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}};
  const int *a = kAxes[int(o)];
  return mulD(mulD(axisRotationD(a[0], radians[a[0]]), axisRotationD(a[1], radians[a[1]])),
              axisRotationD(a[2], radians[a[2]]));
}
} // namespace

TEST(Transform, NearGimbalTheDoubleAnglesRebuildTheRotation) {
  // The bug this guards against: the middle angle from asin and the outer
  // angles each from entries of the order of cos(middle) rebuilt a rotation
  // at 89.9999 degrees 0.09 off (float input noise), and even a double
  // rotation to about 1e-5 at its lock threshold. Random outer angles, the
  // middle one at +-(90 - delta) degrees down to exactly 90, every order:
  // the angles must rebuild the rotation to within 1e-9.
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> outer(-3.1, 3.1), noise(-1, 1);
  const int middle[] = {1, 2, 0, 2, 0, 1};
  const double deltas[] = {1, 0.1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-12, 0};
  double worst = 0;
  for (RotateOrder o : kOrders)
    for (double delta : deltas)
      for (double sign : {1.0, -1.0})
        for (int n = 0; n < 50; ++n) {
          double angles[3] = {outer(rng), outer(rng), outer(rng)};
          angles[middle[int(o)]] = sign * (90 - delta) * kPi / 180;
          Rot r = byOrderD(angles, o);
          // Half the rotations with noise of a float matrix's order, as a
          // pose's local matrix has: the rebuild must match it, noise and all,
          // as closely as its distance from a rotation allows (~1e-16 here).
          if (n % 2)
            for (auto &row : r)
              for (double &x : row)
                x += 1e-14 * noise(rng);
          double m[3][3], back[3];
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              m[i][j] = r[i][j];
          eulerAngles(m, o, back);
          const Rot rebuilt = byOrderD(back, o);
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
              worst = std::max(worst, std::fabs(rebuilt[i][j] - r[i][j]));
              ASSERT_NEAR(rebuilt[i][j], r[i][j], 1e-9)
                  << "order " << int(o) << " middle 90 - " << delta << " element " << i << j;
            }
        }
  std::printf("near gimbal, double: max rebuilt rotation element error %.3g\n", worst);
}

TEST(Transform, ExactGimbalLockSetsTheLastAngleToZero) {
  // Worked by hand, xyz, middle angle 90: Rx(a) Ry(90) has rows (0, 0, -1),
  // (sin a, cos a, 0), (cos a, -sin a, 0); times Rz(c) the last two become
  // (sin(a-c), cos(a-c), 0) and (cos(a-c), -sin(a-c), 0). Only a - c is
  // defined, and the lock rule gives it all to the first angle: (30, 90,
  // 10) comes back (20, 90, 0).
  const double in[3] = {30 * kPi / 180, kPi / 2, 10 * kPi / 180};
  const Rot r = byOrderD(in, RotateOrder::XYZ);
  double m[3][3], back[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m[i][j] = r[i][j];
  eulerAngles(m, RotateOrder::XYZ, back);
  EXPECT_NEAR(back[0] * 180 / kPi, 20, 1e-9);
  EXPECT_NEAR(back[1] * 180 / kPi, 90, 1e-6);
  EXPECT_EQ(back[2], 0);
}

TEST(Transform, InverseAffine) {
  JointChannels c;
  c.translate[0] = 4; c.rotate[1] = 33; c.scale[2] = 2;
  float jo[3] = {10, 0, 0};
  Mat4 m = composeLocal(c, jo, RotateOrder::ZXY);
  expectMatNear(multiply(m, inverseAffine(m)), identity(), 1e-5f);
}

// Maya's joint matrix S * RA * R * JO * IS * T (Transform.h, with the
// Autodesk joint node page it cites), worked by hand on axis-aligned cases.
TEST(Transform, RotateAxisActsBeforeTheRotation) {
  // RA = Rz(90) then R = Rx(90), row vectors: X -> Y (Rz) -> Z (Rx), so the
  // first row (the image of X) is (0, 0, 1); Y -> -X (Rz) -> -X: (-1, 0, 0);
  // Z -> Z (Rz) -> -Y (Rx): (0, -1, 0). The other product R * RA would map
  // X -> X -> Y: the first row (0, 1, 0).
  JointChannels c;
  c.rotate[0] = 90;
  c.translate[0] = 7;
  const float jo[3] = {0, 0, 0}, ra[3] = {0, 0, 90};
  const Mat4 expected = {0, 0, 1, 0, -1, 0, 0, 0, 0, -1, 0, 0, 7, 0, 0, 1};
  expectMatNear(composeLocal(c, orientMatrix(jo, ra), RotateOrder::XYZ), expected, 1e-6f);
}

TEST(Transform, SegmentScaleCompensateDividesTheParentScaleOutOfTheColumns) {
  // S = diag(3, 1, 1), R = Rz(90), parent scale (2, 4, 1): S * R has rows
  // (0, 3, 0), (-1, 0, 0), (0, 0, 1); IS = diag(1/2, 1/4, 1) divides its
  // columns: (0, 0.75, 0), (-0.5, 0, 0), (0, 0, 1). The translation row is
  // T's alone.
  JointChannels c;
  c.rotate[2] = 90;
  c.scale[0] = 3;
  c.translate[1] = 5;
  const float jo[3] = {0, 0, 0}, parentScale[3] = {2, 4, 1};
  const Mat4 expected = {0, 0.75f, 0, 0, -0.5f, 0, 0, 0, 0, 0, 1, 0, 0, 5, 0, 1};
  const Mat4 m = composeLocal(c, orientMatrix(jo), RotateOrder::XYZ, parentScale);
  expectMatNear(m, expected, 1e-6f);
  // And back: the channels, with the same parent scale.
  JointChannels back;
  decomposeLocal(m, orientMatrix(jo), RotateOrder::XYZ, kAllChannels, back, parentScale);
  EXPECT_NEAR(back.scale[0], 3, 1e-6f);
  EXPECT_NEAR(back.scale[1], 1, 1e-6f);
  EXPECT_NEAR(back.rotate[2], 90, 1e-5f);
  EXPECT_NEAR(back.rotate[0], 0, 1e-5f);
  EXPECT_EQ(back.translate[1], 5);
}

TEST(Transform, RoundTripWithRotateAxisAndParentScale) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<float> angle(-80, 80), sc(0.5f, 2.0f);
  for (RotateOrder o : kOrders) {
    for (int n = 0; n < 200; ++n) {
      JointChannels c;
      float jo[3], ra[3], parentScale[3];
      for (int i = 0; i < 3; ++i) {
        c.rotate[i] = angle(rng);
        c.scale[i] = sc(rng);
        c.translate[i] = angle(rng);
        jo[i] = angle(rng);
        ra[i] = angle(rng);
        parentScale[i] = sc(rng);
      }
      const OrientMatrix frame = orientMatrix(jo, ra);
      JointChannels back;
      decomposeLocal(composeLocal(c, frame, o, parentScale), frame, o, kAllChannels, back,
                     parentScale);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(back.scale[i], c.scale[i], 2e-5f * c.scale[i]);
        EXPECT_NEAR(back.rotate[i], c.rotate[i], 2e-3f) << "order " << int(o) << " axis " << i;
        EXPECT_EQ(back.translate[i], c.translate[i]);
      }
    }
  }
}

TEST(Transform, NoRotateAxisAndNoParentScaleChangeNoBit) {
  // A zero rotate axis and no parent scale compute exactly what the
  // orient-only functions do (the .rigc characters made before them).
  JointChannels c;
  c.rotate[0] = 12; c.rotate[1] = -34; c.rotate[2] = 56;
  c.scale[1] = 1.5f;
  const float jo[3] = {10, 20, 30}, zero[3] = {0, 0, 0};
  const Mat4 a = composeLocal(c, jo, RotateOrder::ZYX);
  EXPECT_EQ(composeLocal(c, orientMatrix(jo, zero), RotateOrder::ZYX), a);
  JointChannels x = decomposeLocal(a, jo, RotateOrder::ZYX), y;
  decomposeLocal(a, orientMatrix(jo, zero), RotateOrder::ZYX, kAllChannels, y);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(x.rotate[i], y.rotate[i]);
    EXPECT_EQ(x.scale[i], y.scale[i]);
  }
}

} // namespace

namespace {
/// |got - exact| in units of the last place of the double nearest `exact`.
double ulpsFrom(double got, long double exact) {
  const double nearest = static_cast<double>(exact);
  const double ulp = std::nextafter(std::fabs(nearest), INFINITY) - std::fabs(nearest);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact)) / ulp;
}
} // namespace

// The decomposition's own atan2 and asin against the C library's long double
// ones (64-bit mantissas, an independent computation): within 2 and 3 ulps on
// random arguments in every quadrant, with one coordinate far smaller than the
// other too; and atan2's special cases (signed zeros, infinities, NaN) are
// the C library's.
TEST(Transform, DecompositionAtan2AndAsinAreDoublePrecision) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(-1, 1), sine(-0.8660254037844386, 0.8660254037844386);
  double atan2Worst = 0, asinWorst = 0;
  for (int i = 0; i < 200000; ++i) {
    double y = coordinate(rng), x = coordinate(rng);
    if (i % 3 == 1)
      y *= 1e-7;
    if (i % 3 == 2)
      x *= 1e-7;
    atan2Worst = std::max(atan2Worst, ulpsFrom(detail::decompositionAtan2(y, x), atan2l(y, x)));
    const double s = sine(rng);
    asinWorst = std::max(asinWorst, ulpsFrom(detail::decompositionAsin(s), asinl(s)));
  }
  EXPECT_LE(atan2Worst, 2.0);
  EXPECT_LE(asinWorst, 3.0);
  const double specials[] = {0.0, -0.0, 1.0, -1.0, INFINITY, -INFINITY, NAN};
  for (double y : specials)
    for (double x : specials) {
      const double got = detail::decompositionAtan2(y, x), want = std::atan2(y, x);
      if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(got)) << y << ", " << x;
        continue;
      }
      EXPECT_NEAR(got, want, 4e-16) << y << ", " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << y << ", " << x;
    }
}
