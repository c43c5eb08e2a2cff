#include "rigc/Transform.h"

#include "CloneForAvx2.h"
#include "Lanes.h"

#include <cmath>
#include <cstring>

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

/// The three axes in the order they are applied: a table, not a switch, since
/// every compose and decompose asks (indexed by Maya's rotateOrder value,
/// which the loaders check is 0..5).
constexpr std::array<int, 3> kAxesOf[6] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1},
                                           {0, 2, 1}, {1, 0, 2}, {2, 1, 0}};
inline const std::array<int, 3> &axesOf(RotateOrder order) {
  return kAxesOf[static_cast<unsigned>(order) < 6 ? static_cast<unsigned>(order) : 0];
}

Mat3 rotation3(const double radians[3], RotateOrder order) {
  auto axes = axesOf(order);
  Mat3 r = axisRotation(axes[0], radians[axes[0]]);
  r = mul3(r, axisRotation(axes[1], radians[axes[1]]));
  return mul3(r, axisRotation(axes[2], radians[axes[2]]));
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

namespace {
/// A matrix row of four floats, stored at once (Lanes.h's 128-bit vector
/// where the compiler has vectors, else an array it copies as it can).
#if RIGC_HAVE_VECTORS
using Row = lanes::Lanes4::F;
#else
using Row = std::array<float, 4>;
#endif
} // namespace

RIGC_CLONE_FOR_AVX2 Mat4 inverseAffine(const Mat4 &m) {
  // Invert the 3x3 part by cofactors, then the translation: t' = -t * A^-1.
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      a[i][j] = m[i * 4 + j];
  // The adjugate, row-major, times 1 / det: one division, not nine (the
  // pose job inverts a matrix per parent joint; the products differ from
  // the quotients by an ulp or two of a double, below the float result's).
  const double adj[9] = {a[1][1] * a[2][2] - a[1][2] * a[2][1],
                         a[0][2] * a[2][1] - a[0][1] * a[2][2],
                         a[0][1] * a[1][2] - a[0][2] * a[1][1],
                         a[1][2] * a[2][0] - a[1][0] * a[2][2],
                         a[0][0] * a[2][2] - a[0][2] * a[2][0],
                         a[0][2] * a[1][0] - a[0][0] * a[1][2],
                         a[1][0] * a[2][1] - a[1][1] * a[2][0],
                         a[0][1] * a[2][0] - a[0][0] * a[2][1],
                         a[0][0] * a[1][1] - a[0][1] * a[1][0]};
  const double det = a[0][0] * adj[0] + a[0][1] * adj[3] + a[0][2] * adj[6];
  if (std::fabs(det) < 1e-30)
    return identity();
  const double reciprocal = 1 / det;
  double inv[9];
  for (int k = 0; k < 9; ++k)
    inv[k] = adj[k] * reciprocal;
  double t[3];
  for (int j = 0; j < 3; ++j) {
    t[j] = 0;
    for (int k = 0; k < 3; ++k)
      t[j] -= m[12 + k] * inv[k * 3 + j];
  }
  // Each row stored as one 16-byte vector: the job's multiply reads the
  // inverse a row at a time soon after, and a row written as four 4-byte
  // stores (what the compiler makes of element-wise assignments) cannot be
  // forwarded to that load, a stall per row.
  Mat4 r;
  for (int i = 0; i < 4; ++i) {
    const double *from = i < 3 ? inv + i * 3 : t;
    const Row row = {static_cast<float>(from[0]), static_cast<float>(from[1]),
                     static_cast<float>(from[2]), i < 3 ? 0.0f : 1.0f};
    std::memcpy(r.data() + i * 4, &row, sizeof row);
  }
  return r;
}

Mat4 rotationMatrix(const float degrees[3], RotateOrder order) {
  double rad[3] = {degrees[0] * kDegToRad, degrees[1] * kDegToRad, degrees[2] * kDegToRad};
  return fromMat3(rotation3(rad, order));
}

namespace {
/// A rotation (degrees, xyz order) and its inverse, the transpose.
void rotationAndInverse(const float degrees[3], double rotation[3][3], double inverse[3][3]) {
  double rad[3] = {degrees[0] * kDegToRad, degrees[1] * kDegToRad, degrees[2] * kDegToRad};
  Mat3 m = rotation3(rad, RotateOrder::XYZ);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      rotation[i][j] = m[i][j];
      inverse[i][j] = m[j][i]; // a rotation's inverse is its transpose
    }
}

Mat3 toMat3(const double m[3][3]) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i][j] = m[i][j];
  return r;
}
} // namespace

OrientMatrix orientMatrix(const float jo[3]) {
  OrientMatrix r;
  rotationAndInverse(jo, r.rotation, r.inverse);
  return r;
}

OrientMatrix orientMatrix(const float jo[3], const float rotateAxis[3]) {
  OrientMatrix r = orientMatrix(jo);
  r.hasAxis = rotateAxis[0] != 0 || rotateAxis[1] != 0 || rotateAxis[2] != 0;
  double unused[3][3];
  if (r.hasAxis)
    rotationAndInverse(rotateAxis, r.axis, unused);
  return r;
}

Mat4 composeLocal(const JointChannels &c, const OrientMatrix &jo, RotateOrder order,
                  const float *parentScale) {
  double rad[3] = {c.rotate[0] * kDegToRad, c.rotate[1] * kDegToRad, c.rotate[2] * kDegToRad};
  Mat3 m = mul3(rotation3(rad, order), toMat3(jo.rotation));
  if (jo.hasAxis)
    m = mul3(toMat3(jo.axis), m);
  // S * M scales the rows of M; M * IS divides its columns by the parent's scale.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m[i][j] *= c.scale[i];
  if (parentScale)
    for (int j = 0; j < 3; ++j)
      if (parentScale[j] != 0)
        for (int i = 0; i < 3; ++i)
          m[i][j] /= parentScale[j];
  Mat4 r = fromMat3(m);
  r[12] = c.translate[0];
  r[13] = c.translate[1];
  r[14] = c.translate[2];
  return r;
}

Mat4 composeLocal(const JointChannels &c, const float jo[3], RotateOrder order) {
  return composeLocal(c, orientMatrix(jo), order);
}

// Euler angles (radians, indexed by axis) of a pure rotation R in `order`.
//
// The matrix is relabelled so that the first applied axis becomes X, the
// second Y, the third Z: R'[m][n] = R[p[m]][p[n]], that is R' = P R P^T.
// For an even permutation (xyz, yzx, zxy) R' is Rx(a) Ry(b) Rz(c) exactly;
// conjugating by an odd one (a reflection) reverses every rotation, so R'
// is Rx(-a) Ry(-b) Rz(-c). For R = Rx(a) Ry(b) Rz(c):
//   row 0 = (cos b cos c, cos b sin c, -sin b),
//   R[1][2] = sin a cos b,  R[2][2] = cos a cos b,
// and Rx(a)^T R = Ry(b) Rz(c), whose row 1 is (-sin c, cos c, 0).
namespace {

/// atan(u) for |u| <= tan(pi/8), in double: Cephes' rational approximation
/// (atan.c, S. L. Moshier, Cephes Math Library 2.8, "may be used freely"),
/// peak relative error 1.9e-16 on its interval, as its documentation measures.
inline double atanReduced(double u) {
  const double z = u * u;
  const double p = (((-8.750608600031904122785e-01 * z - 1.615753718733365076637e+01) * z -
                     7.500855792314704667340e+01) * z - 1.228866684490136173410e+02) * z -
                   6.485021904942025371773e+01;
  const double q = ((((z + 2.485846490142306297962e+01) * z + 1.650270098316988542046e+02) * z +
                     4.328810604912902668951e+02) * z + 4.853903996359136964868e+02) * z +
                   1.945506571482613964425e+02;
  return u + u * (z * p / q);
}

/// atan2(y, x) in double, within 2 ulps of the exact angle (measured on 2e7
/// random pairs against long double; test/unit/pose/TransformTest.cpp), for
/// the decomposition's angles: glibc's atan2 and asin save and restore the
/// rounding mode around every call and were about 30% of the pose job. One
/// division reduces (|x|, |y|) to an argument within tan(pi/8) (Cephes'
/// reduction, taken on the pair rather than on the rounded quotient), then
/// the quadrant. Non-finite, huge and (0, 0) arguments go to std::atan2,
/// which knows their conventions.
inline double atan2Double(double y, double x) {
  constexpr double kPiOver2 = 1.57079632679489655800, kPiOver2Low = 6.123233995736765886130e-17;
  constexpr double kPiOver4 = 0.78539816339744827900;
  constexpr double kPi = 3.14159265358979311600, kPiLow = 1.2246467991473532e-16;
  constexpr double kTan3PiOver8 = 2.41421356237309504880, kTanPiOver8 = 0.41421356237309504880;
  const double ax = std::fabs(x), ay = std::fabs(y);
  if (!(ax < 1e300 && ay < 1e300) || (ax == 0 && ay == 0))
    return std::atan2(y, x);
  double angle; // of (ax, ay), in [0, pi/2]
  if (ay <= kTanPiOver8 * ax)
    angle = atanReduced(ay / ax);
  else if (ay > kTan3PiOver8 * ax)
    angle = kPiOver2 - atanReduced(ax / ay) + kPiOver2Low;
  else
    angle = kPiOver4 + atanReduced((ay - ax) / (ay + ax)) + 0.5 * kPiOver2Low;
  if (std::signbit(x))
    angle = kPi - angle + kPiLow;
  return std::copysign(angle, y);
}

/// asin(s) for |s| <= sqrt(0.75) (the well-conditioned middle angle), as
/// atan2(s, cos) with cos = sqrt((1 - s)(1 + s)): within 3 ulps (measured as
/// atan2Double's). A NaN stays a NaN.
inline double asinDouble(double s) { return atan2Double(s, std::sqrt((1 - s) * (1 + s))); }

/// sin^2 of the middle angle at and below which (middle angle within +-60
/// degrees) the angles are well-conditioned and each is read from its own
/// entries, as rigc always did: b = asin(-q02), c = atan2(q01, q00).
constexpr double kWellConditionedSin2 = 0.75;
/// cos^2 of the middle angle below which it is taken as gimbal lock: the
/// last angle is then 0 and the first takes the rest. What that costs the
/// rebuilt rotation is of the order of cos b itself (1e-10 here), so the
/// lock changes nothing a double rotation can tell; it only gives the
/// exactly locked poses their conventional channels.
constexpr double kLockCos2 = 1e-20;

/// The angles of `wanted` (bits: first, middle, last) of the relabelled
/// rotation q(r, s), signs as for an even order. The first angle is always
/// atan2(q12, q22). Beyond +-60 degrees the other two are computed so that
/// they stay consistent with it where all three are ill-conditioned (near
/// gimbal lock a float matrix fixes the outer angles only to about its
/// noise / cos b):
///   * the middle angle is atan2(sin b, cos b) with cos b the length of
///     row 0's first two entries, not asin(-q02), whose slope 1 / cos b
///     amplifies the noise in q02;
///   * the last angle is read from row 1 of Rx(a)^T q, which is
///     (-sin c, cos c, ~0) for the first angle just computed, whatever its
///     error: sin c = sa q20 - ca q10, cos c = ca q11 - sa q21. Entries of
///     order 1, so a and c together rebuild q to its own rounding, where
///     atan2(q01, q00) (entries of order cos b, whose noise is independent
///     of a's) rebuilt it only to noise / cos b.
/// (sa, ca) enter unnormalised, (y, x) = r (sa, ca) with r > 0, which
/// scales both arguments of the last atan2 alike. The two rules agree to
/// twice the matrix's noise where they meet.
template <class Q> void eulerAngles(const Q &q, unsigned wanted, double angles[3]) {
  const double q02 = q(0, 2);
  if (q02 * q02 <= kWellConditionedSin2) { // no entry computed that is not used
    if (wanted & 2)
      angles[1] = asinDouble(-q02);
    if (wanted & 1)
      angles[0] = atan2Double(q(1, 2), q(2, 2));
    if (wanted & 4)
      angles[2] = atan2Double(q(0, 1), q(0, 0));
    return;
  }
  const double q00 = q(0, 0), q01 = q(0, 1), cos2 = q00 * q00 + q01 * q01;
  if (wanted & 2)
    angles[1] = atan2Double(-q02, std::sqrt(cos2));
  if (!(wanted & 5))
    return;
  const bool lock = cos2 < kLockCos2;
  const double y = lock ? -q(2, 1) : q(1, 2), x = lock ? q(1, 1) : q(2, 2);
  if (wanted & 1)
    angles[0] = atan2Double(y, x);
  if (!(wanted & 4))
    return;
  if (lock || (y == 0 && x == 0)) // at lock, or a matrix that is no rotation
    angles[2] = 0;
  else
    angles[2] = atan2Double(y * q(2, 0) - x * q(1, 0), x * q(1, 1) - y * q(2, 1));
}

bool isOdd(RotateOrder order) {
  return order == RotateOrder::XZY || order == RotateOrder::YXZ || order == RotateOrder::ZYX;
}

} // namespace

namespace detail {
double decompositionAtan2(double y, double x) { return atan2Double(y, x); }
double decompositionAsin(double s) { return asinDouble(s); }
} // namespace detail

void eulerAngles(const double rotation[3][3], RotateOrder order, double radians[3]) {
  const std::array<int, 3> &p = axesOf(order);
  double angles[3];
  eulerAngles([&](int r, int s) { return rotation[p[r]][p[s]]; }, 7u, angles);
  const double sign = isOdd(order) ? -1.0 : 1.0;
  for (int n = 0; n < 3; ++n)
    radians[p[n]] = sign * angles[n];
}

RIGC_CLONE_FOR_AVX2 void decomposeLocal(const Mat4 &local, const OrientMatrix &jo, RotateOrder order, unsigned wanted,
                    JointChannels &c, const float *parentScale) {
  for (int k = 0; k < 3; ++k)
    if (wanted >> k & 1)
      c.translate[k] = local[12 + k];
  const unsigned rotateAxes = wanted >> 3 & 7, scaleAxes = wanted >> 6 & 7;
  if (!rotateAxes && !scaleAxes)
    return;
  // The rotation is read through q = P R P^T (above): row p[0] of
  // R = M * JO^-1 gives the middle angle (and decides gimbal lock); rows
  // p[1] and p[2] are needed only for the outer angles. Rows and entries
  // nobody needs are not computed; each one that is computed is the same
  // sum as in the full product, so the same bits.
  const std::array<int, 3> &p = axesOf(order);
  const unsigned angles = (rotateAxes >> p[0] & 1) | (rotateAxes >> p[1] & 1) << 1 |
                          (rotateAxes >> p[2] & 1) << 2;
  // With a rotate axis, R = RA^-1 * U * JO^-1 mixes every row of U.
  const unsigned rotationRows = !rotateAxes ? 0u
                                : jo.hasAxis ? 7u
                                             : (1u << p[0]) | (angles & 5 ? 1u << p[1] | 1u << p[2] : 0u);
  // Undo IS first: X = M * IS^-1 multiplies column j by the parent's scale
  // (in float, as the matrix is; a joint without compensation reads `local`
  // itself, so its bits are what they were before compensation existed).
  Mat4 compensated;
  const Mat4 *x = &local;
  if (parentScale) {
    compensated = local;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (parentScale[j] != 0)
          compensated[i * 4 + j] = local[i * 4 + j] * parentScale[j];
    x = &compensated;
  }
  Mat3 m{};
  for (int i = 0; i < 3; ++i) {
    if (!(scaleAxes >> i & 1) && !(rotationRows >> i & 1))
      continue;
    double len = 0;
    for (int j = 0; j < 3; ++j)
      len += double((*x)[i * 4 + j]) * (*x)[i * 4 + j];
    len = std::sqrt(len);
    if (scaleAxes >> i & 1)
      c.scale[i] = static_cast<float>(len);
    // One division per row, not three: the products differ from the
    // quotients by an ulp or two of a double, far below the float channels'.
    if (rotationRows >> i & 1) {
      const double inverse = len > 0 ? 1 / len : 0;
      for (int j = 0; j < 3; ++j)
        m[i][j] = len > 0 ? (*x)[i * 4 + j] * inverse : (i == j ? 1.0 : 0.0);
    }
  }
  if (!rotateAxes)
    return;
  if (jo.hasAxis) { // m = RA^-1 * U = RA^T * U
    Mat3 u = m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        m[i][j] = jo.axis[0][i] * u[0][j] + jo.axis[1][i] * u[1][j] + jo.axis[2][i] * u[2][j];
  }
  // q[r][s] = R[p[r]][p[s]] = sum_k M[p[r]][k] * JO^-1[k][p[s]], as mul3 sums it.
  auto q = [&](int r, int s) {
    const int i = p[r], j = p[s];
    return m[i][0] * jo.inverse[0][j] + m[i][1] * jo.inverse[1][j] + m[i][2] * jo.inverse[2][j];
  };
  double a[3];
  eulerAngles(q, angles, a);
  const double toDegrees = isOdd(order) ? -kRadToDeg : kRadToDeg;
  for (int n = 0; n < 3; ++n)
    if (angles >> n & 1)
      c.rotate[p[n]] = static_cast<float>(a[n] * toDegrees);
}

JointChannels decomposeLocal(const Mat4 &local, const float jo[3], RotateOrder order) {
  JointChannels c;
  decomposeLocal(local, orientMatrix(jo), order, kAllChannels, c);
  return c;
}

} // namespace rigc
