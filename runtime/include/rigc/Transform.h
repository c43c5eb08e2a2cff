//===- Transform.h - Maya joint channels <-> matrices -----------------------===//
//
// Maya's conventions, which the whole pose pipeline follows:
//   * 4x4 matrices, 16 floats row-major, row vectors (p' = p * M), so the
//     translation sits in elements 12, 13, 14;
//   * a joint's local matrix is  S * R(rotateOrder) * JO * T  and its model
//     matrix is  local * parentModel;
//   * R(xyz) = Rx * Ry * Rz: with row vectors the leftmost factor acts first,
//     so "xyz" rotates about X, then Y, then Z, as Maya's rotate order says;
//   * the joint orient JO is always applied in xyz order;
//   * angles in the channel structs are degrees.
//
// decomposeLocal inverts composeLocal: it removes translation, scale (row
// lengths; a negative scale is not recovered and comes back positive with the
// rotation absorbing the flip), the joint orient, and extracts Euler angles in
// the joint's order. At gimbal lock (middle angle at +-90 degrees) only the
// sum or difference of the outer angles is defined: the last angle is set to
// 0 and the first absorbs the rest, so the matrix is still reproduced.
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
/// a * b (row vectors: apply a, then b).
Mat4 multiply(const Mat4 &a, const Mat4 &b);
/// Inverse of an affine matrix (last column 0, 0, 0, 1). Singular -> identity.
Mat4 inverseAffine(const Mat4 &m);

/// Rotation matrix of Euler angles (degrees) in a rotate order.
Mat4 rotationMatrix(const float degrees[3], RotateOrder order);
/// S * R(order) * JO * T.
Mat4 composeLocal(const JointChannels &c, const float jointOrientDegrees[3], RotateOrder order);
/// The inverse of composeLocal (see the header comment on gimbal lock and scale).
JointChannels decomposeLocal(const Mat4 &local, const float jointOrientDegrees[3],
                             RotateOrder order);

} // namespace rigc
