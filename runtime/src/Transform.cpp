#include "rigc/Transform.h"

#include <cmath>

namespace rigc {

namespace {
constexpr double kDegToRad = 0.017453292519943295769;
constexpr double kRadToDeg = 57.295779513082320876;

using Mat3 = std::array<std::array<double, 3>, 3>;

Mat3 axisRotation(int axis, double radians) {
  double c = std::cos(radians), s = std::sin(radians);
  Mat3 m{};
  m[0][0] = m[1][1] = m[2][2] = 1;
  // Row-vector rotations (p' = p * M): about X, y' = y c - z s, z' = y s + z c.
  int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m[i][i] = c;
  m[i][j] = s;
  m[j][i] = -s;
  m[j][j] = c;
  return m;
}

Mat3 mul3(const Mat3 &a, const Mat3 &b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}

/// The three axes in the order they are applied.
std::array<int, 3> axesOf(RotateOrder order) {
  switch (order) {
  case RotateOrder::XYZ: return {0, 1, 2};
  case RotateOrder::YZX: return {1, 2, 0};
  case RotateOrder::ZXY: return {2, 0, 1};
  case RotateOrder::XZY: return {0, 2, 1};
  case RotateOrder::YXZ: return {1, 0, 2};
  case RotateOrder::ZYX: return {2, 1, 0};
  }
  return {0, 1, 2};
}

Mat3 rotation3(const double radians[3], RotateOrder order) {
  auto axes = axesOf(order);
  Mat3 r = axisRotation(axes[0], radians[axes[0]]);
  r = mul3(r, axisRotation(axes[1], radians[axes[1]]));
  return mul3(r, axisRotation(axes[2], radians[axes[2]]));
}

/// Euler angles (radians, indexed by axis) of a pure rotation in `order`.
///
/// The matrix is relabelled so that the first applied axis becomes X, the
/// second Y, the third Z: R'[m][n] = R[p[m]][p[n]], that is R' = P R P^T.
/// For an even permutation (xyz, yzx, zxy) R' is Rx(a) Ry(b) Rz(c) exactly;
/// conjugating by an odd one (a reflection) reverses every rotation, so R'
/// is Rx(-a) Ry(-b) Rz(-c). The xyz extraction, for
///   R = Rx(a) Ry(b) Rz(c):  R[0][2] = -sin b,  R[0][1]/R[0][0] = tan c,
///                           R[1][2]/R[2][2] = tan a,
/// and at gimbal lock (cos b ~ 0), c = 0 and a = atan2(-R[2][1], R[1][1]).
std::array<double, 3> extractEuler(const Mat3 &r, RotateOrder order) {
  auto p = axesOf(order);
  bool odd = order == RotateOrder::XZY || order == RotateOrder::YXZ || order == RotateOrder::ZYX;
  Mat3 q{};
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n)
      q[m][n] = r[p[m]][p[n]];
  double sb = -q[0][2];
  sb = sb > 1 ? 1 : (sb < -1 ? -1 : sb);
  double b = std::asin(sb);
  double a, c;
  if (std::fabs(q[0][2]) < 1.0 - 1e-9) {
    a = std::atan2(q[1][2], q[2][2]);
    c = std::atan2(q[0][1], q[0][0]);
  } else {
    c = 0;
    a = std::atan2(-q[2][1], q[1][1]);
  }
  std::array<double, 3> angles{};
  double sign = odd ? -1.0 : 1.0;
  angles[p[0]] = sign * a;
  angles[p[1]] = sign * b;
  angles[p[2]] = sign * c;
  return angles;
}

Mat4 fromMat3(const Mat3 &m) {
  Mat4 r = identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i * 4 + j] = static_cast<float>(m[i][j]);
  return r;
}
} // namespace

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 multiply(const Mat4 &a, const Mat4 &b) {
  Mat4 r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r[i * 4 + j] = a[i * 4 + 0] * b[0 * 4 + j] + a[i * 4 + 1] * b[1 * 4 + j] +
                     a[i * 4 + 2] * b[2 * 4 + j] + a[i * 4 + 3] * b[3 * 4 + j];
  return r;
}

Mat4 inverseAffine(const Mat4 &m) {
  // Invert the 3x3 part by cofactors, then the translation: t' = -t * A^-1.
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      a[i][j] = m[i * 4 + j];
  double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  if (std::fabs(det) < 1e-30)
    return identity();
  double inv[3][3] = {
      {c00 / det, (a[0][2] * a[2][1] - a[0][1] * a[2][2]) / det,
       (a[0][1] * a[1][2] - a[0][2] * a[1][1]) / det},
      {c01 / det, (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / det,
       (a[0][2] * a[1][0] - a[0][0] * a[1][2]) / det},
      {c02 / det, (a[0][1] * a[2][0] - a[0][0] * a[2][1]) / det,
       (a[0][0] * a[1][1] - a[0][1] * a[1][0]) / det}};
  Mat4 r = identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i * 4 + j] = static_cast<float>(inv[i][j]);
  for (int j = 0; j < 3; ++j) {
    double t = 0;
    for (int k = 0; k < 3; ++k)
      t -= m[12 + k] * inv[k][j];
    r[12 + j] = static_cast<float>(t);
  }
  return r;
}

Mat4 rotationMatrix(const float degrees[3], RotateOrder order) {
  double rad[3] = {degrees[0] * kDegToRad, degrees[1] * kDegToRad, degrees[2] * kDegToRad};
  return fromMat3(rotation3(rad, order));
}

Mat4 composeLocal(const JointChannels &c, const float jo[3], RotateOrder order) {
  double rad[3] = {c.rotate[0] * kDegToRad, c.rotate[1] * kDegToRad, c.rotate[2] * kDegToRad};
  double joRad[3] = {jo[0] * kDegToRad, jo[1] * kDegToRad, jo[2] * kDegToRad};
  Mat3 m = mul3(rotation3(rad, order), rotation3(joRad, RotateOrder::XYZ));
  // S * M scales the rows of M.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m[i][j] *= c.scale[i];
  Mat4 r = fromMat3(m);
  r[12] = c.translate[0];
  r[13] = c.translate[1];
  r[14] = c.translate[2];
  return r;
}

JointChannels decomposeLocal(const Mat4 &local, const float jo[3], RotateOrder order) {
  JointChannels c;
  c.translate[0] = local[12];
  c.translate[1] = local[13];
  c.translate[2] = local[14];
  Mat3 m{};
  for (int i = 0; i < 3; ++i) {
    double len = 0;
    for (int j = 0; j < 3; ++j)
      len += double(local[i * 4 + j]) * local[i * 4 + j];
    len = std::sqrt(len);
    c.scale[i] = static_cast<float>(len);
    for (int j = 0; j < 3; ++j)
      m[i][j] = len > 0 ? local[i * 4 + j] / len : (i == j ? 1.0 : 0.0);
  }
  // R = M * JO^-1, and JO^-1 = JO^T for a rotation.
  double joRad[3] = {jo[0] * kDegToRad, jo[1] * kDegToRad, jo[2] * kDegToRad};
  Mat3 joM = rotation3(joRad, RotateOrder::XYZ);
  Mat3 joT{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      joT[i][j] = joM[j][i];
  auto angles = extractEuler(mul3(m, joT), order);
  for (int i = 0; i < 3; ++i)
    c.rotate[i] = static_cast<float>(angles[i] * kRadToDeg);
  return c;
}

} // namespace rigc
