//===- Transform.h - Maya joint channels <-> matrices -----------------------===//
//
// Maya's conventions, which the whole pose pipeline follows:
//   * 4x4 matrices, 16 floats row-major, row vectors (p' = p * M), so the
//     translation sits in elements 12, 13, 14;
//   * a joint's local matrix is  S * RA * R(rotateOrder) * JO * IS * T  and
//     its model matrix is  local * parentModel. This is the joint node's
//     matrix as Maya documents it ("matrix = [S] * [RO] * [R] * [JO] * [IS] *
//     [T]", help.autodesk.com/cloudhelp/ENU/MayaCRE-Tech-Docs/Nodes/joint.html):
//     RA is the rotateAxis ("Rotate Orient"), applied in xyz order as the
//     transform node's RA = AX * AY * AZ (.../Nodes/transform.html), and IS
//     the inverse of the parent's scale when segmentScaleCompensate is on
//     (Maya connects the parent's .scale to the child's .inverseScale), the
//     identity otherwise. IS acts on the 3x3 part only: the translation row
//     is T's, so a child still moves with its parent's scale;
//   * R(xyz) = Rx * Ry * Rz: with row vectors the leftmost factor acts first,
//     so "xyz" rotates about X, then Y, then Z, as Maya's rotate order says;
//   * the joint orient JO is always applied in xyz order;
//   * angles in the channel structs are degrees.
//
// decomposeLocal inverts composeLocal: it removes translation, the inverse
// parent scale (when given), scale (row lengths; a negative scale is not
// recovered and comes back positive with the rotation absorbing the flip),
// the rotate axis and the joint orient, and extracts Euler angles in the
// joint's order (eulerAngles below). Beyond a middle angle of +-60 degrees
// the middle angle comes from atan2 and the last from the first, so near
// gimbal lock, where the outer angles are ill-conditioned, the three still
// rebuild the rotation to its rounding. At gimbal lock (cos of the middle
// angle below 1e-10) only the sum or difference of the outer angles is
// defined: the last angle is set to 0 and the first absorbs the rest.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <array>

namespace rigc {

using Mat4 = std::array<float, 16>;

/// Maya's rotateOrder enum values.
enum class RotateOrder : unsigned char { XYZ = 0, YZX = 1, ZXY = 2, XZY = 3, YXZ = 4, ZYX = 5 };

struct JointChannels {
  float translate[3] = {0, 0, 0};
  float rotate[3] = {0, 0, 0};       ///< degrees, applied in the joint's rotate order
  float scale[3] = {1, 1, 1};
};

Mat4 identity();
/// a * b (row vectors: apply a, then b). Inline: the pose job does two or
/// three per joint per frame, and inlined the result goes straight to its
/// destination instead of through a returned temporary. Each element is
/// ((a0*b0 + a1*b1) + a2*b2) + a3*b3, the same rounding wherever it is inlined
/// (the project builds with -ffp-contract=off).
inline Mat4 multiply(const Mat4 &a, const Mat4 &b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r[i * 4 + j] = a[i * 4 + 0] * b[0 * 4 + j] + a[i * 4 + 1] * b[1 * 4 + j] +
                     a[i * 4 + 2] * b[2 * 4 + j] + a[i * 4 + 3] * b[3 * 4 + j];
  return r;
}
/// Inverse of an affine matrix (last column 0, 0, 0, 1). Singular -> identity.
Mat4 inverseAffine(const Mat4 &m);

/// Rotation matrix of Euler angles (degrees) in a rotate order.
Mat4 rotationMatrix(const float degrees[3], RotateOrder order);
/// S * R(order) * JO * T (no rotate axis, no segment scale compensation).
Mat4 composeLocal(const JointChannels &c, const float jointOrientDegrees[3], RotateOrder order);
/// The inverse of composeLocal (see the header comment on gimbal lock and scale).
JointChannels decomposeLocal(const Mat4 &local, const float jointOrientDegrees[3],
                             RotateOrder order);

/// The Euler angles (radians, indexed by axis: radians[0] about X) of a
/// rotation matrix (row vectors, rotation[i][j] row i column j) in `order`,
/// by decomposeLocal's rule, in double: what decomposeLocal does to the
/// matrix once scale, rotate axis and joint orient are removed.
void eulerAngles(const double rotation[3][3], RotateOrder order, double radians[3]);

namespace detail {
/// The atan2 and asin (for |s| <= sqrt(3)/2) eulerAngles and decomposeLocal
/// use: double precision within 2 and 3 ulps of the exact angle, inline and
/// without glibc's rounding-mode save and restore per call (Transform.cpp).
/// Declared for their test.
double decompositionAtan2(double y, double x);
double decompositionAsin(double s);
} // namespace detail

/// A joint orient's rotation matrix (and its inverse, the transpose), and the
/// rotate axis's when it is not zero, in the double precision composeLocal
/// and decomposeLocal compute them in. Both are bind-time constants, so the
/// pose job (rigc/Character.h) builds this once per joint at load instead of
/// six sin/cos per joint per frame; the overloads below give the
/// angle-taking ones' results bit for bit. A zero rotate axis is left out
/// (hasAxis false), so a joint without one computes exactly what it did
/// before rotate axes were supported.
struct OrientMatrix {
  double rotation[3][3];
  double inverse[3][3];
  bool hasAxis = false;
  double axis[3][3]; ///< RA, when hasAxis (its inverse is its transpose)
};
OrientMatrix orientMatrix(const float jointOrientDegrees[3]);
/// With a rotate axis (degrees, xyz order).
OrientMatrix orientMatrix(const float jointOrientDegrees[3], const float rotateAxisDegrees[3]);
/// S * RA * R(order) * JO * IS * T. `parentScale` is the parent's scale
/// channels when segmentScaleCompensate applies (IS = its inverse; a zero
/// component divides nothing), nullptr for IS = identity.
Mat4 composeLocal(const JointChannels &c, const OrientMatrix &jo, RotateOrder order,
                  const float *parentScale = nullptr);

/// Channel bits for decomposeLocal's `wanted`: bit k is channel k in
/// translateX .. scaleZ order (rigc/Character.h's plug-map order).
inline constexpr unsigned kAllChannels = 0x1FF;
/// decomposeLocal restricted to the channels in `wanted`: those are written
/// into `out` (with exactly the values the full decomposition gives), the
/// others are left as they were. Skips the trigonometry of rotation angles
/// nobody reads, and the whole rotation when no rotate channel is wanted.
void decomposeLocal(const Mat4 &local, const OrientMatrix &jo, RotateOrder order, unsigned wanted,
                    JointChannels &out, const float *parentScale = nullptr);

} // namespace rigc
