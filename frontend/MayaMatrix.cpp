//===- MayaMatrix.cpp - matrix algebra on scalar trees ----------------------===//
//
// The formulas are Maya's row-vector ones (docs/maya-nodes.md, "Matrices");
// each function's comment gives the algebra it writes out.
//
//===----------------------------------------------------------------------===//
#include "frontend/MayaMatrix.h"

#include "frontend/MayaNodes.h"

#include <cmath>

namespace rigc::frontend {

using ast::BinaryOp;
using ast::ExprPtr;

bool isNumber(const ast::Expr &e, double v) {
  return e.kind == ast::Expr::Kind::Number && e.number == v;
}

namespace {
const ast::Expr *numberOf(const ExprPtr &e) {
  return e->kind == ast::Expr::Kind::Number ? e.get() : nullptr;
}
} // namespace

ExprPtr MatrixAlgebra::number(double v) const { return maya_expr::number(v, loc_); }

MatrixExprs MatrixAlgebra::copy(const MatrixExprs &m) const {
  MatrixExprs r;
  for (int k = 0; k < 16; ++k)
    r[k] = maya_expr::clone(*m[k]);
  return r;
}

MatrixExprs MatrixAlgebra::atoms(MatrixExprs m) const {
  for (ExprPtr &e : m)
    e = atom(std::move(e));
  return m;
}

ExprPtr MatrixAlgebra::add(ExprPtr a, ExprPtr b) const {
  if (numberOf(a) && numberOf(b))
    return number(a->number + b->number);
  if (isNumber(*a, 0))
    return b;
  if (isNumber(*b, 0))
    return a;
  return maya_expr::binary(BinaryOp::Add, std::move(a), std::move(b));
}

ExprPtr MatrixAlgebra::sub(ExprPtr a, ExprPtr b) const {
  if (numberOf(a) && numberOf(b))
    return number(a->number - b->number);
  if (isNumber(*b, 0))
    return a;
  if (isNumber(*a, 0))
    return neg(std::move(b));
  return maya_expr::binary(BinaryOp::Sub, std::move(a), std::move(b));
}

ExprPtr MatrixAlgebra::mul(ExprPtr a, ExprPtr b) const {
  if (numberOf(a) && numberOf(b))
    return number(a->number * b->number);
  if (isNumber(*a, 0) || isNumber(*b, 0))
    return number(0); // a structural zero: the term is not there
  if (isNumber(*a, 1))
    return b;
  if (isNumber(*b, 1))
    return a;
  if (isNumber(*a, -1))
    return neg(std::move(b));
  if (isNumber(*b, -1))
    return neg(std::move(a));
  return maya_expr::binary(BinaryOp::Mul, std::move(a), std::move(b));
}

ExprPtr MatrixAlgebra::div(ExprPtr a, ExprPtr b) const {
  if (numberOf(a) && numberOf(b))
    return number(a->number / b->number);
  if (isNumber(*b, 1))
    return a;
  if (isNumber(*a, 0))
    return a;
  return maya_expr::binary(BinaryOp::Div, std::move(a), std::move(b));
}

ExprPtr MatrixAlgebra::neg(ExprPtr a) const {
  if (numberOf(a))
    return number(-a->number);
  auto e = std::make_unique<ast::Expr>(ast::Expr::Kind::Unary, a->loc);
  e->unaryOp = ast::UnaryOp::Neg;
  e->opLoc = a->loc;
  e->depth = static_cast<uint16_t>(a->depth + 1);
  e->operands.push_back(std::move(a));
  return e;
}

ExprPtr MatrixAlgebra::call(std::string_view name, std::vector<ExprPtr> args) const {
  return maya_expr::call(name, std::move(args));
}

ExprPtr MatrixAlgebra::dot3(const ExprPtr *a, const ExprPtr *b) const {
  ExprPtr sum = number(0);
  for (int k = 0; k < 3; ++k)
    sum = add(std::move(sum), mul(maya_expr::clone(*a[k]), maya_expr::clone(*b[k])));
  return sum;
}

MatrixExprs MatrixAlgebra::identity() const {
  MatrixExprs r;
  for (int k = 0; k < 16; ++k)
    r[k] = number(k % 5 == 0 ? 1 : 0);
  return r;
}

// (a * b)[i][j] = sum_k a[i][k] * b[k][j]
MatrixExprs MatrixAlgebra::multiply(const MatrixExprs &a, const MatrixExprs &b) const {
  MatrixExprs r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      ExprPtr sum = number(0);
      for (int k = 0; k < 4; ++k)
        sum = add(std::move(sum), mul(maya_expr::clone(*a[i * 4 + k]), maya_expr::clone(*b[k * 4 + j])));
      r[i * 4 + j] = atom(std::move(sum));
    }
  return r;
}

MatrixExprs MatrixAlgebra::transpose(const MatrixExprs &m) const {
  MatrixExprs r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      r[i * 4 + j] = maya_expr::clone(*m[j * 4 + i]);
  return r;
}

namespace {
/// The 3x3 determinant of the elements of `m` in rows `rows` and columns
/// `cols`: a(ei - fh) - b(di - fg) + c(dh - eg).
ExprPtr det3(const MatrixAlgebra &A, const MatrixExprs &m, const int rows[3], const int cols[3]) {
  auto e = [&](int r, int c) { return maya_expr::clone(*m[rows[r] * 4 + cols[c]]); };
  auto minor = [&](int c1, int c2) {
    return A.sub(A.mul(e(1, c1), e(2, c2)), A.mul(e(1, c2), e(2, c1)));
  };
  ExprPtr d = A.mul(e(0, 0), minor(1, 2));
  d = A.sub(std::move(d), A.mul(e(0, 1), minor(0, 2)));
  return A.add(std::move(d), A.mul(e(0, 2), minor(0, 1)));
}

bool isAffine(const MatrixExprs &m) {
  return isNumber(*m[3], 0) && isNumber(*m[7], 0) && isNumber(*m[11], 0) && isNumber(*m[15], 1);
}
} // namespace

// Affine (last column structurally 0, 0, 0, 1): A^-1 = adj(A) / det(A) on the
// 3x3 part and t' = -t * A^-1, as rigc/Transform.h's inverseAffine. Otherwise
// inverse[i][j] = cofactor[j][i] / det with det = sum_c m[0][c] cofactor[0][c].
MatrixExprs MatrixAlgebra::inverse(const MatrixExprs &m) const {
  const int n = isAffine(m) ? 3 : 4;
  auto others = [&](int skip, int out[3]) {
    for (int k = 0, o = 0; k < n; ++k)
      if (k != skip)
        out[o++] = k;
  };
  std::array<ExprPtr, 16> cofactor;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      int rows[3], cols[3];
      if (n == 3) {
        // 2x2 minors of the 3x3 part.
        others(r, rows);
        others(c, cols);
        ExprPtr minor = sub(mul(maya_expr::clone(*m[rows[0] * 4 + cols[0]]), maya_expr::clone(*m[rows[1] * 4 + cols[1]])),
                            mul(maya_expr::clone(*m[rows[0] * 4 + cols[1]]), maya_expr::clone(*m[rows[1] * 4 + cols[0]])));
        cofactor[r * 4 + c] = atom((r + c) % 2 ? neg(std::move(minor)) : std::move(minor));
      } else {
        others(r, rows);
        others(c, cols);
        ExprPtr minor = det3(*this, m, rows, cols);
        cofactor[r * 4 + c] = atom((r + c) % 2 ? neg(std::move(minor)) : std::move(minor));
      }
    }
  ExprPtr det = number(0);
  for (int c = 0; c < n; ++c)
    det = add(std::move(det), mul(maya_expr::clone(*m[c]), maya_expr::clone(*cofactor[c])));
  det = atom(std::move(det));
  MatrixExprs r = identity();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      r[i * 4 + j] = atom(div(maya_expr::clone(*cofactor[j * 4 + i]), maya_expr::clone(*det)));
  if (n == 3)
    for (int j = 0; j < 3; ++j) {
      ExprPtr t = number(0);
      for (int k = 0; k < 3; ++k)
        t = sub(std::move(t), mul(maya_expr::clone(*m[12 + k]), maya_expr::clone(*r[k * 4 + j])));
      r[12 + j] = atom(std::move(t));
    }
  return r;
}

namespace {
/// The three axes of a rotate order in the order they are applied
/// (rigc/Transform.h: xyz rotates about X first).
constexpr int kAxesOf[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}};
} // namespace

// About axis k (row vectors): with i = k+1, j = k+2 (mod 3), m[i][i] = m[j][j]
// = cos, m[i][j] = sin, m[j][i] = -sin, as AD-xf's AX, AY, AZ.
MatrixExprs MatrixAlgebra::eulerRotation(const Vector3Exprs &radians, RotateOrder order) const {
  const int *axes = kAxesOf[static_cast<unsigned>(order) % 6];
  MatrixExprs r = identity();
  for (int step = 0; step < 3; ++step) {
    const int k = axes[step], i = (k + 1) % 3, j = (k + 2) % 3;
    if (isNumber(*radians[k], 0))
      continue;
    std::vector<ExprPtr> a1, a2;
    a1.push_back(maya_expr::clone(*radians[k]));
    a2.push_back(maya_expr::clone(*radians[k]));
    ExprPtr c = atom(call("cos", std::move(a1))), s = atom(call("sin", std::move(a2)));
    MatrixExprs axis = identity();
    axis[i * 4 + i] = maya_expr::clone(*c);
    axis[j * 4 + j] = std::move(c);
    axis[i * 4 + j] = maya_expr::clone(*s);
    axis[j * 4 + i] = neg(std::move(s));
    r = multiply(r, axis);
  }
  return r;
}

MatrixExprs MatrixAlgebra::constantRotation(const float degrees[3]) const {
  const OrientMatrix o = orientMatrix(degrees);
  MatrixExprs r = identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[i * 4 + j] = number(o.rotation[i][j]);
  return r;
}

// The row-vector matrix of q = (x, y, z, w) is the transpose of the
// column-vector one; with s = 2 / |q|^2 (2 for a unit quaternion):
//   [1 - s(yy + zz)   s(xy + zw)       s(xz - yw)    ]
//   [s(xy - zw)       1 - s(xx + zz)   s(yz + xw)    ]
//   [s(xz + yw)       s(yz - xw)       1 - s(xx + yy)]
MatrixExprs MatrixAlgebra::quaternionRotation(const std::array<ExprPtr, 4> &q) const {
  auto c = [&](int k) { return maya_expr::clone(*q[k]); };
  auto p = [&](int a, int b) { return atom(mul(c(a), c(b))); };
  ExprPtr xx = p(0, 0), yy = p(1, 1), zz = p(2, 2), ww = p(3, 3);
  ExprPtr xy = p(0, 1), xz = p(0, 2), yz = p(1, 2), xw = p(0, 3), yw = p(1, 3), zw = p(2, 3);
  auto k = [](const ExprPtr &e) { return maya_expr::clone(*e); };
  ExprPtr norm = add(add(k(xx), k(yy)), add(k(zz), k(ww)));
  ExprPtr s = atom(div(number(2), std::move(norm)));
  auto term = [&](ExprPtr v) { return mul(k(s), std::move(v)); };
  MatrixExprs r = identity();
  r[0] = atom(sub(number(1), term(add(k(yy), k(zz)))));
  r[1] = atom(term(add(k(xy), k(zw))));
  r[2] = atom(term(sub(k(xz), k(yw))));
  r[4] = atom(term(sub(k(xy), k(zw))));
  r[5] = atom(sub(number(1), term(add(k(xx), k(zz)))));
  r[6] = atom(term(add(k(yz), k(xw))));
  r[8] = atom(term(add(k(xz), k(yw))));
  r[9] = atom(term(sub(k(yz), k(xw))));
  r[10] = atom(sub(number(1), term(add(k(xx), k(yy)))));
  return r;
}

// S * SH * R * T: rows sx r0, sy (shxy r0 + r1), sz (shxz r0 + shyz r1 + r2), t.
MatrixExprs MatrixAlgebra::composeTransform(const Vector3Exprs &t, const MatrixExprs &rotation,
                                            const Vector3Exprs &s, const Vector3Exprs &sh) const {
  auto k = [](const ExprPtr &e) { return maya_expr::clone(*e); };
  MatrixExprs r = identity();
  for (int j = 0; j < 3; ++j) {
    r[j] = atom(mul(k(s[0]), k(rotation[j])));
    r[4 + j] = atom(mul(k(s[1]), add(mul(k(sh[0]), k(rotation[j])), k(rotation[4 + j]))));
    ExprPtr row2 = add(add(mul(k(sh[1]), k(rotation[j])), mul(k(sh[2]), k(rotation[4 + j]))), k(rotation[8 + j]));
    r[8 + j] = atom(mul(k(s[2]), std::move(row2)));
    r[12 + j] = k(t[j]);
  }
  return r;
}

// Rows a0, a1, a2 of the 3x3 part: sx = |a0|, r0 = a0 / sx; u = a1.r0,
// a1' = a1 - u r0, sy = |a1'|, r1 = a1' / sy, shxy = u / sy; v = a2.r0,
// w = a2.r1, a2' = a2 - v r0 - w r1, r2 = r0 x r1 (so det R = +1),
// sz = a2'.r2 (negative for a mirroring matrix), shxz = v / sz, shyz = w / sz.
MatrixAlgebra::Decomposition MatrixAlgebra::decompose(const std::function<Vector3Exprs(int)> &row,
                                                     const Stager &stage, const std::string &name) const {
  auto k = [](const ExprPtr &e) { return maya_expr::clone(*e); };
  auto length = [&](const ExprPtr *v) {
    std::vector<ExprPtr> args;
    args.push_back(dot3(v, v));
    return atom(call("sqrt", std::move(args)));
  };
  // Each stage's values: the scale, the shears, then the unit row.
  auto atomsOf = [&](std::vector<ExprPtr> v) {
    for (ExprPtr &e : v)
      e = atom(std::move(e));
    return v;
  };
  auto x = [&] { // sx, r0
    return atomsOf(stage(name + ".x", [&] {
      Vector3Exprs a0 = row(0);
      std::vector<ExprPtr> v;
      v.push_back(length(a0.data()));
      for (int j = 0; j < 3; ++j)
        v.push_back(div(k(a0[j]), k(v[0])));
      return v;
    }));
  };
  auto y = [&] { // sy, shxy, r1
    return atomsOf(stage(name + ".y", [&] {
      Vector3Exprs a1 = row(1);
      std::vector<ExprPtr> p = x();
      ExprPtr u = atom(dot3(a1.data(), &p[1]));
      ExprPtr b1[3];
      for (int j = 0; j < 3; ++j)
        b1[j] = atom(sub(k(a1[j]), mul(k(u), k(p[1 + j]))));
      std::vector<ExprPtr> v;
      v.push_back(length(b1));
      v.push_back(div(k(u), k(v[0])));
      for (int j = 0; j < 3; ++j)
        v.push_back(div(k(b1[j]), k(v[0])));
      return v;
    }));
  };
  std::vector<ExprPtr> zs = atomsOf(stage(name + ".z", [&] { // sz, shxz, shyz, r2
    Vector3Exprs a2 = row(2);
    std::vector<ExprPtr> p = x(), q = y();
    const ExprPtr *r0 = &p[1], *r1 = &q[2];
    ExprPtr v = atom(dot3(a2.data(), r0)), w = atom(dot3(a2.data(), r1));
    ExprPtr b2[3], r2[3];
    for (int j = 0; j < 3; ++j) {
      b2[j] = atom(sub(sub(k(a2[j]), mul(k(v), k(r0[j]))), mul(k(w), k(r1[j]))));
      const int s1 = (j + 1) % 3, s2 = (j + 2) % 3;
      r2[j] = atom(sub(mul(k(r0[s1]), k(r1[s2])), mul(k(r0[s2]), k(r1[s1]))));
    }
    std::vector<ExprPtr> out;
    out.push_back(atom(dot3(b2, r2)));
    out.push_back(div(k(v), k(out[0])));
    out.push_back(div(k(w), k(out[0])));
    for (ExprPtr &e : r2)
      out.push_back(std::move(e));
    return out;
  }));
  std::vector<ExprPtr> xs = x(), ys = y();
  Decomposition d;
  d.rotation = identity();
  d.scale = {std::move(xs[0]), std::move(ys[0]), std::move(zs[0])};
  d.shear = {std::move(ys[1]), std::move(zs[1]), std::move(zs[2])};
  for (int j = 0; j < 3; ++j) {
    d.rotation[j] = std::move(xs[1 + j]);
    d.rotation[4 + j] = std::move(ys[2 + j]);
    d.rotation[8 + j] = std::move(zs[3 + j]);
  }
  return d;
}

// Relabel q[r][s] = R[p[r]][p[s]] with p the order's axes; b =
// asin(clamp(-q02)), a = atan2(q12, q22), c = atan2(q01, q00); at gimbal lock
// (hypot(q00, q01) < 1e-6, float32's resolution of cos b) c = 0 and a =
// atan2(-q21, q11); an odd order negates all three. This is decomposeLocal's
// rule (rigc/Transform.h) for a middle angle within 60 degrees; beyond it the
// runtime now takes b by atan2 and c from a, which is more accurate near
// gimbal lock, and this compiled form does not yet (docs/maya-nodes.md).
Vector3Exprs MatrixAlgebra::eulerAngles(const MatrixExprs &r, RotateOrder order) const {
  const int *p = kAxesOf[static_cast<unsigned>(order) % 6];
  auto q = [&](int a, int b) { return maya_expr::clone(*r[p[a] * 4 + p[b]]); };
  auto args = [](ExprPtr a, ExprPtr b) {
    std::vector<ExprPtr> v;
    v.push_back(std::move(a));
    v.push_back(std::move(b));
    return v;
  };
  ExprPtr gimbal = atom(maya_expr::binary(BinaryOp::Lt, call("hypot", args(q(0, 0), q(0, 1))), number(1e-6)));
  std::vector<ExprPtr> clampArgs;
  clampArgs.push_back(number(-1));
  clampArgs.push_back(number(1));
  clampArgs.push_back(neg(q(0, 2)));
  std::vector<ExprPtr> asinArgs;
  asinArgs.push_back(call("clamp", std::move(clampArgs)));
  ExprPtr b = call("asin", std::move(asinArgs));
  ExprPtr a = maya_expr::ternary(maya_expr::clone(*gimbal), call("atan2", args(neg(q(2, 1)), q(1, 1))),
                                 call("atan2", args(q(1, 2), q(2, 2))));
  ExprPtr c = maya_expr::ternary(maya_expr::clone(*gimbal), number(0), call("atan2", args(q(0, 1), q(0, 0))));
  const bool odd = order == RotateOrder::XZY || order == RotateOrder::YXZ || order == RotateOrder::ZYX;
  Vector3Exprs out;
  out[p[0]] = atom(odd ? neg(std::move(a)) : std::move(a));
  out[p[1]] = atom(odd ? neg(std::move(b)) : std::move(b));
  out[p[2]] = atom(odd ? neg(std::move(c)) : std::move(c));
  return out;
}

// Shepperd's method, row vectors: with t = R00 + R11 + R22, the largest of
// 4w^2 = 1 + t, 4x^2 = 1 + R00 - R11 - R22, 4y^2 = 1 - R00 + R11 - R22,
// 4z^2 = 1 - R00 - R11 + R22 is taken by a square root and the others from
//   4wx = R12 - R21, 4wy = R20 - R02, 4wz = R01 - R10,
//   4xy = R01 + R10, 4xz = R02 + R20, 4yz = R12 + R21;
// then q is negated when w < 0 (q and -q are one rotation).
std::array<ExprPtr, 4> MatrixAlgebra::quaternion(const MatrixExprs &r) const {
  auto e = [&](int i, int j) { return maya_expr::clone(*r[i * 4 + j]); };
  ExprPtr d[3] = {e(0, 0), e(1, 1), e(2, 2)};
  auto k = [](const ExprPtr &x) { return maya_expr::clone(*x); };
  // Products 4ab of the components (a, b in x, y, z, w = 0..3).
  ExprPtr wx = atom(sub(e(1, 2), e(2, 1))), wy = atom(sub(e(2, 0), e(0, 2))), wz = atom(sub(e(0, 1), e(1, 0)));
  ExprPtr xy = atom(add(e(0, 1), e(1, 0))), xz = atom(add(e(0, 2), e(2, 0))), yz = atom(add(e(1, 2), e(2, 1)));
  const ExprPtr *pair[4][4] = {{nullptr, &xy, &xz, &wx}, {&xy, nullptr, &yz, &wy},
                               {&xz, &yz, nullptr, &wz}, {&wx, &wy, &wz, nullptr}};
  const double sign[4][3] = {{1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, 1, 1}};
  std::array<ExprPtr, 4> candidate[4]; // candidate[c]: component c from the root
  for (int c = 0; c < 4; ++c) {
    ExprPtr square = number(1);
    for (int j = 0; j < 3; ++j)
      square = add(std::move(square), mul(number(sign[c][j]), k(d[j])));
    std::vector<ExprPtr> sq;
    sq.push_back(std::move(square));
    ExprPtr root = atom(mul(number(0.5), call("sqrt", std::move(sq)))); // |component c|
    ExprPtr four = atom(mul(number(4), k(root)));
    for (int o = 0; o < 4; ++o)
      candidate[c][o] = o == c ? k(root) : atom(div(k(*pair[c][o]), k(four)));
  }
  // t > 0: from w; else the largest diagonal entry's component.
  auto lt = [&](ExprPtr a, ExprPtr b) { return maya_expr::binary(BinaryOp::Lt, std::move(a), std::move(b)); };
  ExprPtr trace = atom(add(add(k(d[0]), k(d[1])), k(d[2])));
  std::array<ExprPtr, 4> q;
  for (int o = 0; o < 4; ++o) {
    ExprPtr zOrY = maya_expr::ternary(lt(k(d[1]), k(d[2])), k(candidate[2][o]), k(candidate[1][o]));
    ExprPtr xFirst = maya_expr::ternary(
        maya_expr::binary(BinaryOp::And, maya_expr::binary(BinaryOp::Ge, k(d[0]), k(d[1])),
                          maya_expr::binary(BinaryOp::Ge, k(d[0]), k(d[2]))),
        k(candidate[0][o]), std::move(zOrY));
    q[o] = atom(maya_expr::ternary(lt(number(0), k(trace)), k(candidate[3][o]), std::move(xFirst)));
  }
  ExprPtr flip = atom(maya_expr::ternary(lt(k(q[3]), number(0)), number(-1), number(1)));
  for (int o = 0; o < 4; ++o)
    q[o] = atom(mul(k(flip), std::move(q[o])));
  return q;
}

// q = q_c (x) q_b (x) q_a for the order (a, b, c), a applied first: under row
// vectors R(q1) * R(q2) is R(q2 (x) q1) in Hamilton's product, and the axis
// quaternion of angle r about axis k, (sin(r/2) e_k, cos(r/2)), is the matrix
// of eulerRotation's factor for k (docs/maya-nodes.md, "Matrices").
std::array<ExprPtr, 4> MatrixAlgebra::eulerQuaternion(const Vector3Exprs &radians, RotateOrder order) const {
  const int *axes = kAxesOf[static_cast<unsigned>(order) % 6];
  auto k = [](const ExprPtr &e) { return maya_expr::clone(*e); };
  std::array<ExprPtr, 4> q = {number(0), number(0), number(0), number(1)};
  for (int step = 0; step < 3; ++step) {
    const int axis = axes[step];
    if (isNumber(*radians[axis], 0))
      continue;
    ExprPtr half = atom(mul(number(0.5), k(radians[axis])));
    std::vector<ExprPtr> a1, a2;
    a1.push_back(k(half));
    a2.push_back(std::move(half));
    std::array<ExprPtr, 4> p = {number(0), number(0), number(0), atom(call("cos", std::move(a1)))};
    p[axis] = atom(call("sin", std::move(a2)));
    // p (x) q: w = pw qw - pv.qv, v = pw qv + qw pv + pv x qv.
    std::array<ExprPtr, 4> r;
    r[3] = sub(mul(k(p[3]), k(q[3])), dot3(p.data(), q.data()));
    for (int j = 0; j < 3; ++j) {
      const int s1 = (j + 1) % 3, s2 = (j + 2) % 3;
      ExprPtr v = add(mul(k(p[3]), k(q[j])), mul(k(q[3]), k(p[j])));
      r[j] = add(std::move(v), sub(mul(k(p[s1]), k(q[s2])), mul(k(p[s2]), k(q[s1]))));
    }
    for (int j = 0; j < 4; ++j)
      q[j] = atom(std::move(r[j]));
  }
  return q;
}

// slerp(a, b, t) along the shorter arc (the longer when `longest`): with d
// = a.b, b and d negated when d < 0 (when d > 0 for the longer), theta =
// acos(d), a sin((1 - t) theta) / sin theta + b sin(t theta) / sin theta;
// (1 - t) a + t b where sin theta < 1e-6 (the rotations coincide).
std::array<ExprPtr, 4> MatrixAlgebra::slerp(const std::vector<ExprPtr> &a, const std::vector<ExprPtr> &b,
                                            const ExprPtr &t, bool longest) const {
  using maya_expr::binary;
  using maya_expr::clone;
  using maya_expr::ternary;
  ExprPtr d = number(0);
  for (int k = 0; k < 4; ++k)
    d = add(std::move(d), mul(clone(*a[k]), clone(*b[k])));
  d = atom(std::move(d));
  ExprPtr flip = binary(longest ? BinaryOp::Gt : BinaryOp::Lt, clone(*d), number(0));
  ExprPtr sign = atom(ternary(std::move(flip), number(-1), number(1)));
  std::vector<ExprPtr> clampArgs;
  clampArgs.push_back(number(-1));
  clampArgs.push_back(number(1));
  clampArgs.push_back(mul(clone(*sign), clone(*d)));
  std::vector<ExprPtr> acosArgs;
  acosArgs.push_back(call("clamp", std::move(clampArgs)));
  ExprPtr theta = atom(call("acos", std::move(acosArgs)));
  auto sine = [&](ExprPtr x) {
    std::vector<ExprPtr> v;
    v.push_back(std::move(x));
    return atom(call("sin", std::move(v)));
  };
  ExprPtr s = sine(clone(*theta));
  ExprPtr small = atom(binary(BinaryOp::Lt, clone(*s), number(1e-6)));
  ExprPtr u = atom(sub(number(1), clone(*t)));
  ExprPtr k0 = atom(ternary(clone(*small), clone(*u), div(sine(mul(clone(*u), clone(*theta))), clone(*s))));
  ExprPtr k1 = atom(ternary(clone(*small), clone(*t), div(sine(mul(clone(*t), clone(*theta))), clone(*s))));
  k1 = atom(mul(std::move(k1), clone(*sign)));
  std::array<ExprPtr, 4> q;
  for (int k = 0; k < 4; ++k)
    q[k] = atom(add(mul(clone(*k0), clone(*a[k])), mul(clone(*k1), clone(*b[k]))));
  return q;
}

} // namespace rigc::frontend
