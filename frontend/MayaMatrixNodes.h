//===- MayaMatrixNodes.h - lowerings of the matrix and vector nodes ---------===//
//
// The rows of frontend/MayaNodes.cpp's table for decomposeMatrix,
// composeMatrix, multMatrix, inverseMatrix, transposeMatrix,
// fourByFourMatrix, pointMatrixMult, vectorProduct, distanceBetween,
// angleBetween, floatMath and floatCondition name these (issue 19), and
// pairBlend's quaternion blend is here with the other rotations. Each
// follows MayaNodeLowering's contract (MayaNodes.h); formulas and sources
// are in docs/maya-nodes.md.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "frontend/MayaMatrix.h"
#include "frontend/MayaNodes.h"

namespace rigc::frontend::matrix_nodes {

/// The 16 atoms of matrix attribute `key`.
MatrixExprs readMatrix(MayaNodeInputs &in, const std::string &key);
/// The atoms of row `i` of matrix `key`'s 3x3 part.
Vector3Exprs readRow(MayaNodeInputs &in, const std::string &key, int i);
/// The atoms of compound `key` (`inputTranslate` -> X, Y, Z).
Vector3Exprs readVector(MayaNodeInputs &in, const std::string &key);
/// (v, w) * M for w = 1 (a point) or 0 (a vector): row vectors.
Vector3Exprs transformed(MatrixAlgebra &A, const Vector3Exprs &v, const MatrixExprs &m, bool point);
/// v / |v|, IEEE for a zero vector (its result is not documented).
Vector3Exprs normalized(MatrixAlgebra &A, const Vector3Exprs &v);
/// a x b.
Vector3Exprs cross(MatrixAlgebra &A, const Vector3Exprs &a, const Vector3Exprs &b);

ast::ExprPtr decomposeMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr composeMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr multMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr inverseMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr transposeMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr fourByFourMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr pointMatrixMult(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr vectorProduct(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr distanceBetween(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr angleBetween(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr floatMath(MayaNodeInputs &in, std::string_view output, std::string &refusal);
ast::ExprPtr floatCondition(MayaNodeInputs &in, std::string_view output, std::string &refusal);
/// pairBlend's outRotate with rotInterpolation 1 (quaternion) and
/// rotateMode 0: inRotate1 and inRotate2 in rotateOrder as quaternions,
/// slerped by weight along the shorter arc, as Euler angles in rotateOrder.
ast::ExprPtr quaternionPairBlend(MayaNodeInputs &in, std::string_view output, std::string &refusal);

} // namespace rigc::frontend::matrix_nodes
