//===- MayaMatrixNodes.cpp - the matrix and vector nodes' semantics ---------===//
//
// A matrix attribute is 16 keys (MayaNodes.h, matrixElementKey); a matrix
// output is 16 scalar outputs, so `mm.matrixSum` into `dm.inputMatrix`
// connects element by element like any compound. What every output of a
// node needs (a product, a decomposition) is built once per node through
// MayaNodeInputs::shared, and the passes drop the elements nobody reads.
//
//===----------------------------------------------------------------------===//
#include "frontend/MayaMatrixNodes.h"

#include "frontend/MayaMatrix.h"
#include "frontend/MayaScene.h"

#include <cmath>

namespace rigc::frontend::matrix_nodes {

using ast::ExprPtr;
using maya_expr::clone;

// The 16 atoms of matrix attribute `key`.
MatrixExprs readMatrix(MayaNodeInputs &in, const std::string &key) {
  MatrixExprs m;
  for (unsigned k = 0; k < 16; ++k)
    m[k] = in.bind(in.value(matrixElementKey(key, k)));
  return m;
}

// The atoms of row `i` of matrix `key`'s 3x3 part.
Vector3Exprs readRow(MayaNodeInputs &in, const std::string &key, int i) {
  Vector3Exprs v;
  for (int j = 0; j < 3; ++j)
    v[j] = in.bind(in.value(matrixElementKey(key, static_cast<unsigned>(i * 4 + j))));
  return v;
}

// The atoms of compound `key` (`inputTranslate` -> X, Y, Z).
Vector3Exprs readVector(MayaNodeInputs &in, const std::string &key) {
  Vector3Exprs v;
  for (int k = 0; k < 3; ++k)
    v[k] = in.bind(in.value(key + "XYZ"[k]));
  return v;
}

// (v, w) * M for w = 1 (a point) or 0 (a vector): row vectors.
Vector3Exprs transformed(MatrixAlgebra &A, const Vector3Exprs &v, const MatrixExprs &m, bool point) {
  Vector3Exprs r;
  for (int j = 0; j < 3; ++j) {
    ExprPtr sum = point ? clone(*m[12 + j]) : A.number(0);
    for (int i = 0; i < 3; ++i)
      sum = A.add(std::move(sum), A.mul(clone(*v[i]), clone(*m[i * 4 + j])));
    r[j] = A.atom(std::move(sum));
  }
  return r;
}

namespace {
std::vector<ExprPtr> args(ExprPtr a) {
  std::vector<ExprPtr> v;
  v.push_back(std::move(a));
  return v;
}
} // namespace

// v / |v|, IEEE for a zero vector (its result is not documented).
Vector3Exprs normalized(MatrixAlgebra &A, const Vector3Exprs &v) {
  ExprPtr length = A.atom(A.call("sqrt", args(A.dot3(v.data(), v.data()))));
  Vector3Exprs r;
  for (int k = 0; k < 3; ++k)
    r[k] = A.atom(A.div(clone(*v[k]), clone(*length)));
  return r;
}

Vector3Exprs cross(MatrixAlgebra &A, const Vector3Exprs &a, const Vector3Exprs &b) {
  Vector3Exprs r;
  for (int j = 0; j < 3; ++j) {
    const int p = (j + 1) % 3, q = (j + 2) % 3;
    r[j] = A.atom(A.sub(A.mul(clone(*a[p]), clone(*b[q])), A.mul(clone(*a[q]), clone(*b[p]))));
  }
  return r;
}

namespace {

using namespace maya_expr;

MatrixAlgebra algebra(MayaNodeInputs &in) {
  return MatrixAlgebra([&in](ExprPtr v) { return in.bind(std::move(v)); }, in.loc());
}

/// Element `output` (`outputMatrix.m30`) of a node's one matrix output,
/// shared across its 16 elements.
ExprPtr matrixOutput(MayaNodeInputs &in, std::string_view output, const std::function<MatrixExprs()> &make) {
  std::string name;
  unsigned k = 0;
  splitMatrixElementKey(output, name, k);
  return std::move(in.staged(name, [&] { return toVector(make()); })[k]);
}

/// The axis index of an output's last letter (`outputRotateY` -> 1).
int axis(std::string_view output) { return output.back() - 'X'; }

/// A boolean attribute the lowering needs as a constant.
bool constantFlag(MayaNodeInputs &in, const std::string &key, bool &on, std::string &refusal) {
  int v = 0;
  if (!constantEnum(in, key, 1, v, refusal))
    return false;
  on = v != 0;
  return true;
}

/// Refuses an attribute the file leaves unset whose Maya default no source
/// documents (docs/maya-nodes.md, "What rigc does not compile").
bool givenOrRefuse(MayaNodeInputs &in, const std::string &key, std::string_view type, std::string &refusal) {
  if (in.given(key))
    return true;
  refusal = "its ." + key + " is not set, and " + std::string(type) + "'s default for it is not documented";
  return false;
}

} // namespace

// decomposeMatrix: outputTranslate is row 3; outputScale, outputShear (X =
// xy, Y = xz, Z = yz) and the rotation are MatrixAlgebra::decompose's, in a
// stage; outputRotate is the rotation's Euler angles in inputRotateOrder,
// outputQuat its quaternion.
ExprPtr decomposeMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  const std::string out(output);
  if (out.starts_with("outputTranslate")) // row 3, read without the decomposition
    return in.value(matrixElementKey("inputMatrix", 12 + axis(out)));
  MatrixAlgebra A = algebra(in);
  auto decomposition = [&] {
    return A.decompose([&](int i) { return readRow(in, "inputMatrix", i); },
                       [&](const std::string &name, const std::function<std::vector<ExprPtr>()> &make) {
                         return in.staged(name, make);
                       },
                       "decomposition");
  };
  MatrixAlgebra::Decomposition d = decomposition();
  if (out.starts_with("outputScale"))
    return std::move(d.scale[axis(out)]);
  if (out.starts_with("outputShear"))
    return std::move(d.shear[axis(out)]);
  if (out.starts_with("outputRotate")) {
    int order;
    if (!constantEnum(in, "inputRotateOrder", 5, order, refusal))
      return nullptr;
    return std::move(A.eulerAngles(d.rotation, static_cast<RotateOrder>(order))[axis(out)]);
  }
  // outputQuat: its own stage, as its branches are many.
  const int k = out.back() == 'W' ? 3 : axis(out);
  return std::move(in.staged("quaternion", [&] { return toVector(A.quaternion(decomposition().rotation)); })[k]);
}

// composeMatrix: S * SH * R * T, R from inputRotate in inputRotateOrder when
// useEulerRotation is on, else from inputQuat.
ExprPtr composeMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  bool euler;
  int order;
  if (!constantFlag(in, "useEulerRotation", euler, refusal) ||
      !constantEnum(in, "inputRotateOrder", 5, order, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  return matrixOutput(in, output, [&] {
    MatrixExprs r;
    if (euler) {
      r = A.eulerRotation(readVector(in, "inputRotate"), static_cast<RotateOrder>(order));
    } else {
      std::array<ExprPtr, 4> q;
      for (int k = 0; k < 4; ++k)
        q[k] = in.bind(in.value(std::string("inputQuat") + "XYZW"[k]));
      r = A.quaternionRotation(q);
    }
    return A.composeTransform(readVector(in, "inputTranslate"), r, readVector(in, "inputScale"),
                              readVector(in, "inputShear"));
  });
}

// multMatrix: matrixIn[i0] * matrixIn[i1] * ... over the elements present in
// ascending index order (i0 applied first); none is the identity. Each
// partial product of three or more is a stage of its own (`product2`, ...),
// so a long chain stays a product of two per function.
ExprPtr multMatrix(MayaNodeInputs &in, std::string_view output, std::string &) {
  MatrixAlgebra A = algebra(in);
  const std::vector<unsigned> elements = in.indices("matrixIn");
  std::function<MatrixExprs(size_t)> productOf = [&](size_t n) { // of the first n elements
    if (n == 0)
      return A.identity();
    MatrixExprs last = readMatrix(in, "matrixIn[" + std::to_string(elements[n - 1]) + "]");
    if (n == 1)
      return last;
    if (n == 2)
      return A.multiply(productOf(1), last);
    std::vector<ExprPtr> before =
        in.staged("product" + std::to_string(n - 1), [&] { return toVector(productOf(n - 1)); });
    MatrixExprs m;
    for (unsigned k = 0; k < 16; ++k)
      m[k] = in.bind(std::move(before[k]));
    return A.multiply(m, last);
  };
  return matrixOutput(in, output, [&] { return productOf(elements.size()); });
}

// inverseMatrix: the 4x4 inverse (MatrixAlgebra::inverse).
ExprPtr inverseMatrix(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  double m[16];
  bool constant = true;
  for (unsigned k = 0; k < 16; ++k) {
    const std::optional<double> v = in.constant(matrixElementKey("inputMatrix", k));
    constant &= v.has_value();
    m[k] = v.value_or(0);
  }
  if (constant) {
    // A constant singular input: Maya's result for it is not documented.
    MatrixAlgebra A([](ExprPtr v) { return v; }, in.loc());
    MatrixExprs numbers;
    for (unsigned k = 0; k < 16; ++k)
      numbers[k] = A.number(m[k]);
    MatrixExprs inverse = A.inverse(numbers);
    for (const ExprPtr &e : inverse)
      if (!std::isfinite(e->number)) {
        refusal = "its constant .inputMatrix is singular, and Maya's inverse of a singular matrix is "
                  "not documented";
        return nullptr;
      }
  }
  MatrixAlgebra A = algebra(in);
  return matrixOutput(in, output, [&] { return A.inverse(readMatrix(in, "inputMatrix")); });
}

// transposeMatrix: outputMatrix[i][j] = inputMatrix[j][i].
ExprPtr transposeMatrix(MayaNodeInputs &in, std::string_view output, std::string &) {
  std::string name;
  unsigned k = 0;
  splitMatrixElementKey(output, name, k);
  return in.value(matrixElementKey("inputMatrix", (k % 4) * 4 + k / 4));
}

// fourByFourMatrix: output[i][j] = inIJ.
ExprPtr fourByFourMatrix(MayaNodeInputs &in, std::string_view output, std::string &) {
  std::string name;
  unsigned k = 0;
  splitMatrixElementKey(output, name, k);
  return in.value("in" + std::to_string(k / 4) + std::to_string(k % 4));
}

// pointMatrixMult: output = (inPoint, 1) * inMatrix, or (inPoint, 0) *
// inMatrix with vectorMultiply on.
ExprPtr pointMatrixMult(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  bool vector;
  if (!constantFlag(in, "vectorMultiply", vector, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  return std::move(in.shared("output", [&] {
    Vector3Exprs r = transformed(A, readVector(in, "inPoint"), readMatrix(in, "inMatrix"), !vector);
    return toVector(std::move(r));
  })[axis(output)]);
}

// vectorProduct, by operation: 0 input1; 1 input1 . input2 in every
// component (the inputs normalized first with normalizeOutput on); 2
// input1 x input2; 3 (input1, 0) * matrix; 4 (input1, 1) * matrix; with
// normalizeOutput on, 0, 2, 3 and 4 normalize their result.
ExprPtr vectorProduct(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  int op;
  bool normalize;
  if (!constantEnum(in, "operation", 4, op, refusal) || !constantFlag(in, "normalizeOutput", normalize, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  return std::move(in.shared("output", [&] {
    Vector3Exprs a = readVector(in, "input1"), r;
    if (op == 1) {
      Vector3Exprs b = readVector(in, "input2");
      if (normalize) {
        a = normalized(A, a);
        b = normalized(A, b);
      }
      ExprPtr dot = A.atom(A.dot3(a.data(), b.data()));
      for (ExprPtr &e : r)
        e = clone(*dot);
    } else {
      r = op == 0   ? std::move(a)
          : op == 2 ? cross(A, a, readVector(in, "input2"))
                    : transformed(A, a, readMatrix(in, "matrix"), op == 4);
      if (normalize)
        r = normalized(A, r);
    }
    return toVector(std::move(r));
  })[axis(output)]);
}

// distanceBetween: |(point1, 1) * inMatrix1 - (point2, 1) * inMatrix2|.
ExprPtr distanceBetween(MayaNodeInputs &in, std::string_view, std::string &refusal) {
  if (centimetresPer(in.scene().units.linear) != 1.0) {
    // Maya 2015's distance is in the scene's linear unit, 2027's unitless.
    refusal = "the scene's linear unit is '" + in.scene().units.linear +
              "', and whether distanceBetween's points and distance are in it differs between Maya "
              "versions";
    return nullptr;
  }
  MatrixAlgebra A = algebra(in);
  Vector3Exprs p = transformed(A, readVector(in, "point1"), readMatrix(in, "inMatrix1"), true);
  Vector3Exprs q = transformed(A, readVector(in, "point2"), readMatrix(in, "inMatrix2"), true);
  Vector3Exprs d;
  for (int k = 0; k < 3; ++k)
    d[k] = A.atom(A.sub(std::move(p[k]), std::move(q[k])));
  return A.call("sqrt", args(A.dot3(d.data(), d.data())));
}

namespace {

/// The quaternion of angleBetween's rotation of vectors a to b (atoms),
/// unnormalized (quaternionRotation divides by |q|^2): with L = |a| |b|,
/// q = (a x b, L + a.b), which is 2 L cos(angle / 2) times the unit
/// quaternion about the axis by the angle. Where L + a.b <= 1e-5 L (within
/// 0.26 degrees of opposite, where that quaternion vanishes) q = (p, 0), 180
/// degrees about p = |ax| > |az| ? (-ay, ax, 0) : (0, -az, ay), a vector
/// perpendicular to a; where L = 0 (a zero vector) q = (0, 0, 0, 1).
std::array<ExprPtr, 4> betweenQuaternion(MatrixAlgebra &A, const Vector3Exprs &a, const Vector3Exprs &b) {
  auto k = [](const ExprPtr &e) { return clone(*e); };
  auto abs = [&](const ExprPtr &e) { return A.call("abs", args(k(e))); };
  ExprPtr lengths = A.atom(A.mul(A.call("sqrt", args(A.dot3(a.data(), a.data()))),
                                 A.call("sqrt", args(A.dot3(b.data(), b.data())))));
  ExprPtr w = A.atom(A.add(k(lengths), A.dot3(a.data(), b.data())));
  ExprPtr opposite = A.atom(binary(ast::BinaryOp::Le, k(w), A.mul(A.number(1e-5), k(lengths))));
  ExprPtr zero = A.atom(binary(ast::BinaryOp::Le, k(lengths), A.number(0)));
  ExprPtr xFirst = A.atom(binary(ast::BinaryOp::Gt, abs(a[0]), abs(a[2])));
  const Vector3Exprs c = cross(A, a, b);
  Vector3Exprs p;
  p[0] = ternary(k(xFirst), A.neg(k(a[1])), A.number(0));
  p[1] = ternary(k(xFirst), k(a[0]), A.neg(k(a[2])));
  p[2] = ternary(k(xFirst), A.number(0), k(a[1]));
  std::array<ExprPtr, 4> q;
  for (int j = 0; j < 3; ++j)
    q[j] = A.atom(ternary(k(zero), A.number(0), ternary(k(opposite), std::move(p[j]), k(c[j]))));
  q[3] = A.atom(ternary(k(zero), A.number(1), ternary(k(opposite), A.number(0), std::move(w))));
  return q;
}

} // namespace

// angleBetween: angle = acos(clamp(v1 . v2 / (|v1| |v2|), -1, 1)), axis =
// (v1 x v2) / |v1 x v2|, euler the Euler angles (xyz) of the rotation by the
// angle about the axis (betweenQuaternion; the order is rigc's choice, the
// node's is not documented); unset vectors are refused (their defaults are
// not documented).
ExprPtr angleBetween(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  for (const char *v : {"vector1", "vector2"})
    for (char c : {'X', 'Y', 'Z'})
      if (!givenOrRefuse(in, std::string(v) + c, "angleBetween", refusal))
        return nullptr;
  MatrixAlgebra A = algebra(in);
  if (output.starts_with("euler")) { // a stage: it reads its inputs itself
    std::vector<ExprPtr> q = in.staged("rotation", [&] {
      return toVector(betweenQuaternion(A, readVector(in, "vector1"), readVector(in, "vector2")));
    });
    std::array<ExprPtr, 4> atoms;
    for (int j = 0; j < 4; ++j)
      atoms[j] = in.bind(std::move(q[j]));
    return std::move(A.eulerAngles(A.quaternionRotation(atoms), RotateOrder::XYZ)[axis(output)]);
  }
  Vector3Exprs a = readVector(in, "vector1"), b = readVector(in, "vector2");
  if (output == "angle") {
    ExprPtr lengths = A.mul(A.call("sqrt", args(A.dot3(a.data(), a.data()))),
                            A.call("sqrt", args(A.dot3(b.data(), b.data()))));
    std::vector<ExprPtr> clampArgs;
    clampArgs.push_back(A.number(-1));
    clampArgs.push_back(A.number(1));
    clampArgs.push_back(A.div(A.dot3(a.data(), b.data()), std::move(lengths)));
    return A.call("acos", args(A.call("clamp", std::move(clampArgs))));
  }
  return std::move(in.shared("axis", [&] {
    Vector3Exprs r = normalized(A, cross(A, a, b));
    return toVector(std::move(r));
  })[axis(output)]);
}

// floatMath: outFloat = floatA OP floatB for the operations scenes and
// rigging scripts establish: 1 subtract, 2 multiply, 3 divide.
ExprPtr floatMath(MayaNodeInputs &in, std::string_view, std::string &refusal) {
  if (!givenOrRefuse(in, "operation", "floatMath", refusal))
    return nullptr;
  int op;
  if (!constantEnum(in, "operation", 255, op, refusal))
    return nullptr;
  if (op < 1 || op > 3) {
    refusal = "its .operation is " + std::to_string(op) +
              "; rigc compiles the floatMath operations its sources establish, 1 (subtract), 2 "
              "(multiply) and 3 (divide)";
    return nullptr;
  }
  if (!givenOrRefuse(in, "floatA", "floatMath", refusal) || !givenOrRefuse(in, "floatB", "floatMath", refusal))
    return nullptr;
  if (op == 3 && in.constant("floatB") == 0.0) {
    refusal = "it divides by .floatB = 0, and Maya's result for a division by zero is not documented";
    return nullptr;
  }
  static constexpr ast::BinaryOp kOps[] = {ast::BinaryOp::Sub, ast::BinaryOp::Mul, ast::BinaryOp::Div};
  return binary(kOps[op - 1], in.value("floatA"), in.value("floatB"));
}

// floatCondition: outFloat = condition ? floatA : floatB (a non-zero
// condition is true). No source states it; every scene found names its
// inputs so (docs/maya-nodes.md). An unset input is refused: no default is
// documented.
ExprPtr floatCondition(MayaNodeInputs &in, std::string_view, std::string &refusal) {
  for (const char *key : {"condition", "floatA", "floatB"})
    if (!givenOrRefuse(in, key, "floatCondition", refusal))
      return nullptr;
  return ternary(in.value("condition"), in.value("floatA"), in.value("floatB"));
}

// pairBlend, rotInterpolation 1: q_i = the quaternion of inRotate_i in
// rotateOrder; q = slerp(q1, q2, weight), the shorter arc; outRotate = q's
// Euler angles in rotateOrder (MatrixAlgebra::eulerAngles' rule).
ExprPtr quaternionPairBlend(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  int order;
  if (!constantEnum(in, "rotateOrder", 5, order, refusal))
    return nullptr;
  const RotateOrder ro = static_cast<RotateOrder>(order);
  MatrixAlgebra A = algebra(in);
  // q_1 and q_2 are stages of their own: the slerp reads each of them in
  // about ten places (d, theta, its sine, the weights), and the bytecode is
  // a tree, so inline they were written out once per use in each of the
  // four outputs (world.ma's u_pair_quat: 37 KB of code).
  auto quaternionOf = [&](const char *which) {
    return in.staged(std::string("quaternion") + which, [&] { // reads its inputs itself
      Vector3Exprs r;
      for (int k = 0; k < 3; ++k)
        r[k] = in.bind(in.value(std::string("inRotate") + "XYZ"[k] + which));
      return toVector(A.eulerQuaternion(r, ro));
    });
  };
  std::vector<ExprPtr> q = in.staged("rotation", [&] { // a stage: it reads its inputs itself
    std::vector<ExprPtr> q1 = quaternionOf("1"), q2 = quaternionOf("2");
    for (ExprPtr &e : q1)
      e = in.bind(std::move(e));
    for (ExprPtr &e : q2)
      e = in.bind(std::move(e));
    ExprPtr weight = in.bind(in.value("weight"));
    return toVector(A.slerp(q1, q2, weight, false));
  });
  std::array<ExprPtr, 4> atoms;
  for (int j = 0; j < 4; ++j)
    atoms[j] = in.bind(std::move(q[j]));
  return std::move(A.eulerAngles(A.quaternionRotation(atoms), ro)[axis(output)]);
}

} // namespace rigc::frontend::matrix_nodes
