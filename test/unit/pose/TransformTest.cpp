// Channels -> matrix -> channels round trips for every rotate order, checked
// against matrices built independently here from Maya's definitions.
#include "rigc/Transform.h"

#include <gtest/gtest.h>

#include <cmath>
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
      expectMatNear(a, b, 2e-4f);
    }
  }
}

TEST(Transform, InverseAffine) {
  JointChannels c;
  c.translate[0] = 4; c.rotate[1] = 33; c.scale[2] = 2;
  float jo[3] = {10, 0, 0};
  Mat4 m = composeLocal(c, jo, RotateOrder::ZXY);
  expectMatNear(multiply(m, inverseAffine(m)), identity(), 1e-5f);
}

} // namespace
