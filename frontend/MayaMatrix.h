//===- MayaMatrix.h - 4x4 matrices as 16 scalar trees, for the networks -----===//
//
// Issue 19: a matrix in a network is 16 scalar values, row-major, row vectors
// (p' = p * M, Maya's convention and rigc/Transform.h's), so the translation
// is elements 12, 13, 14. Nothing new runs in the runtime: a product is madd
// chains, an inverse cofactors over a determinant, a decomposition sqrt,
// atan2 and asin, all existing operations.
//
// Every function here takes *atoms* (locals or numbers: cheap to copy) and
// binds what it returns through `bind`, so a value used by several elements
// is computed once and a chain of products stays linear in size. A term with
// a structural zero (the 0, 0, 0, 1 last column of an affine matrix, the
// zeros of a rotation about one axis) is left out where the tree is built,
// so an affine matrix costs 12 values at every optimization level.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "frontend/AST.h"
#include "rigc/Transform.h"

#include <array>
#include <functional>
#include <iterator>
#include <vector>

namespace rigc::frontend {

using MatrixExprs = std::array<ast::ExprPtr, 16>;
using Vector3Exprs = std::array<ast::ExprPtr, 3>;
/// MayaNodeInputs::staged: values computed in a function of their own and
/// read back through plugs, in the context of the caller.
using Stager = std::function<std::vector<ast::ExprPtr>(const std::string &name,
                                                       const std::function<std::vector<ast::ExprPtr>()> &make)>;

/// The shared builder: where the trees come from (a SourceLoc) and how a
/// tree becomes an atom (a local of the function being built).
class MatrixAlgebra {
public:
  MatrixAlgebra(std::function<ast::ExprPtr(ast::ExprPtr)> bind, SourceLoc loc)
      : bind_(std::move(bind)), loc_(loc) {}

  ast::ExprPtr number(double v) const;
  ast::ExprPtr atom(ast::ExprPtr e) const { return bind_(std::move(e)); }
  /// Copies of every element.
  MatrixExprs copy(const MatrixExprs &m) const;
  /// Each element bound: the atoms the functions below take.
  MatrixExprs atoms(MatrixExprs m) const;

  // Scalar trees that fold numbers and leave out x*0, x*1, x+0 as they build.
  ast::ExprPtr add(ast::ExprPtr a, ast::ExprPtr b) const;
  ast::ExprPtr sub(ast::ExprPtr a, ast::ExprPtr b) const;
  ast::ExprPtr mul(ast::ExprPtr a, ast::ExprPtr b) const;
  ast::ExprPtr div(ast::ExprPtr a, ast::ExprPtr b) const;
  ast::ExprPtr neg(ast::ExprPtr a) const;
  ast::ExprPtr call(std::string_view name, std::vector<ast::ExprPtr> args) const;
  /// a0*b0 + a1*b1 + a2*b2 of atoms.
  ast::ExprPtr dot3(const ast::ExprPtr *a, const ast::ExprPtr *b) const;

  MatrixExprs identity() const;
  /// a * b (apply a, then b), bound.
  MatrixExprs multiply(const MatrixExprs &a, const MatrixExprs &b) const;
  MatrixExprs transpose(const MatrixExprs &m) const;
  /// The full 4x4 inverse, adjugate / determinant (IEEE: a singular matrix
  /// divides by 0), bound.
  MatrixExprs inverse(const MatrixExprs &m) const;
  /// R(order) of Euler angles in radians (atoms): Ra * Rb * Rc, the first
  /// axis of the order applied first, bound.
  MatrixExprs eulerRotation(const Vector3Exprs &radians, RotateOrder order) const;
  /// A constant rotation from Euler angles in degrees, xyz (joint orient,
  /// rotate axis), in double as rigc/Transform.h computes it.
  MatrixExprs constantRotation(const float degrees[3]) const;
  /// The rotation of a unit quaternion (x, y, z, w), bound.
  MatrixExprs quaternionRotation(const std::array<ast::ExprPtr, 4> &q) const;
  /// S * SH * R * T (composeMatrix; a transform with its pivots at zero).
  MatrixExprs composeTransform(const Vector3Exprs &translate, const MatrixExprs &rotation,
                               const Vector3Exprs &scale, const Vector3Exprs &shear) const;

  /// The parts decomposeMatrix gives, every one an atom.
  struct Decomposition {
    Vector3Exprs translate, scale, shear;
    MatrixExprs rotation; ///< orthonormal rows, determinant +1
  };
  /// The inverse of composeTransform: Gram-Schmidt on the rows in x, y, z
  /// order; a negative determinant puts its sign on the z scale. One stage
  /// per row (`name.x`, `.y`, `.z`), each reading its row of the 3x3 part
  /// with `row` and the rows before it as plugs, so no tree unfolds far.
  Decomposition decompose(const std::function<Vector3Exprs(int)> &row, const Stager &stage,
                          const std::string &name) const;
  /// Euler angles (radians) of a rotation in `order`: decomposeLocal's rule
  /// (rigc/Transform.h) for a middle angle within 60 degrees, and its choice
  /// at exact gimbal lock (last angle 0); between, asin in float (see the .cpp).
  Vector3Exprs eulerAngles(const MatrixExprs &rotation, RotateOrder order) const;
  /// The unit quaternion (x, y, z, w) of a rotation, w >= 0.
  std::array<ast::ExprPtr, 4> quaternion(const MatrixExprs &rotation) const;
  /// The unit quaternion (x, y, z, w) of Euler angles in radians (atoms) in
  /// `order`, eulerRotation's rotation, from the three axis quaternions.
  std::array<ast::ExprPtr, 4> eulerQuaternion(const Vector3Exprs &radians, RotateOrder order) const;
  /// slerp(a, b, t) of unit quaternions (atoms) along the shorter arc (the
  /// longer when `longest`), bound.
  std::array<ast::ExprPtr, 4> slerp(const std::vector<ast::ExprPtr> &a, const std::vector<ast::ExprPtr> &b,
                                    const ast::ExprPtr &t, bool longest) const;

private:
  std::function<ast::ExprPtr(ast::ExprPtr)> bind_;
  SourceLoc loc_;
};

/// The elements of `values`, moved into a vector (what a stage's make() returns).
template <size_t N> std::vector<ast::ExprPtr> toVector(std::array<ast::ExprPtr, N> values) {
  return {std::make_move_iterator(values.begin()), std::make_move_iterator(values.end())};
}

/// Is `e` the number `v`?
bool isNumber(const ast::Expr &e, double v);

} // namespace rigc::frontend
