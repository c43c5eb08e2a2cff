//===- MayaConstraints.cpp - the constraints' semantics ---------------------===//
//
// Row vectors throughout (p' = p * M, MayaMatrix.h). With E(r, ro) the
// rotation of Euler angles r in rotate order ro, rot(M) the orthonormal
// rotation of M's 3x3 part (MatrixAlgebra::decompose) and W the sum of the
// target weights w_i, per target i:
//   pivot   p_i = (tt_i + trp_i + trt_i, 1) * tpm_i
//   local   L_i = E(tr_i, tro_i) * E(tjo_i, xyz)
//   world   Q_i = L_i * rot(tpm_i)                 (orientConstraint)
//           Q_i = E(tor_i, tro_i) * L_i * rot(tpm_i),
//           P_i = (tot_i * L_i + tt_i + trp_i + trt_i, 1) * tpm_i  (parentConstraint)
// and the blends P = sum w_i p_i / W, Q = the sequential slerp of the Q_i by
// w_i / W (Shortest, Longest) or their normalized weighted sum (Average);
// with enableRestPosition on, the rest channels where W = 0.
// docs/maya-nodes.md, "Constraints", gives each formula's source.
//
// Every value several outputs read (a target's rotation, its quaternion, a
// step of the blend, the driven object's rotation) is a stage of its own,
// so the trees stay small (MayaNodeInputs::staged).
//
//===----------------------------------------------------------------------===//
#include "frontend/MayaConstraints.h"

#include "frontend/MayaMatrix.h"
#include "frontend/MayaMatrixNodes.h"
#include "frontend/MayaScene.h"

#include <cmath>
#include <cstdio>

namespace rigc::frontend::constraints {

namespace {

using ast::ExprPtr;
using namespace maya_expr;
using matrix_nodes::readMatrix;
using matrix_nodes::readRow;
using matrix_nodes::readVector;
using matrix_nodes::cross;
using matrix_nodes::normalized;
using matrix_nodes::transformed;

/// A bound on the targets of one constraint (each is a few stages).
constexpr size_t kMaxTargets = 64;

MatrixAlgebra algebra(MayaNodeInputs &in) {
  return MatrixAlgebra([&in](ExprPtr v) { return in.bind(std::move(v)); }, in.loc());
}

std::string targetKey(unsigned i, std::string_view child) {
  return "target[" + std::to_string(i) + "]." + std::string(child);
}

/// The axis index of an output's last letter (`constraintRotateY` -> 1).
int axis(std::string_view output) { return output.back() - 'X'; }

/// The targets of a constraint (the element indices of `.target`), W when
/// every weight is a constant, and whether enableRestPosition is on.
struct Targets {
  std::vector<unsigned> index;
  std::optional<double> constantTotal;
  bool rest = false;
};

/// The targets' weights and W, their sum, read in the function being built
/// (a stage reads its own: a local of another function is not its).
struct Weights {
  std::vector<ExprPtr> weight;
  ExprPtr total;
};

Weights weightsOf(MayaNodeInputs &in, MatrixAlgebra &A, const Targets &t) {
  Weights w;
  w.total = A.number(0);
  for (unsigned i : t.index) {
    w.weight.push_back(in.bind(in.value(targetKey(i, "targetWeight"))));
    w.total = A.add(std::move(w.total), clone(*w.weight.back()));
  }
  w.total = A.atom(std::move(w.total));
  return w;
}

/// False, with `refusal`, when there is no target, enableRestPosition is
/// connected, the weights are constants that sum to 0 with it off (what Maya
/// shows then is not documented) or one is negative (below `-min 0`).
bool readTargets(MayaNodeInputs &in, Targets &t, std::string &refusal) {
  t.index = in.indices("target");
  if (t.index.empty()) {
    refusal = "it has no targets (.target[i])";
    return false;
  }
  if (t.index.size() > kMaxTargets) {
    refusal = "it has more than " + std::to_string(kMaxTargets) + " targets";
    return false;
  }
  int rest;
  if (!constantEnum(in, "enableRestPosition", 1, rest, refusal))
    return false;
  t.rest = rest == 1;
  bool constant = true;
  double sum = 0;
  for (unsigned i : t.index) {
    if (std::optional<double> w = in.constant(targetKey(i, "targetWeight"))) {
      if (*w < 0) {
        char value[32];
        std::snprintf(value, sizeof value, "%g", *w);
        refusal = "the weight of its target " + std::to_string(i) + " is " + value + ", below a weight's minimum 0";
        return false;
      }
      sum += *w;
    } else {
      constant = false;
    }
  }
  if (constant)
    t.constantTotal = sum;
  if (constant && sum == 0 && !t.rest) {
    refusal = "its target weights sum to 0 with its .enableRestPosition off, where what Maya shows is not "
              "documented (with it on, the rest position)";
    return false;
  }
  return true;
}

/// Output `output` where the weights sum to 0 and enableRestPosition is on:
/// the rest channel `rest` + the output's axis letter (`restTranslateX`, a
/// value of the driven object's channel, docs/maya-nodes.md, "Rest
/// position"), else `blended()`. Constant weights fold the choice; others
/// select on W == 0 at run time (the blend divides by W).
ExprPtr restOr(MayaNodeInputs &in, const Targets &t, const std::string &rest, std::string_view output,
               const std::function<ExprPtr()> &blended) {
  if (!t.rest || (t.constantTotal && *t.constantTotal != 0))
    return blended();
  ExprPtr restValue = in.value(rest + output.back());
  if (t.constantTotal)
    return restValue;
  ExprPtr value = blended();
  if (!value)
    return nullptr;
  MatrixAlgebra A = algebra(in);
  ExprPtr atRest = binary(ast::BinaryOp::Eq, std::move(weightsOf(in, A, t).total), A.number(0));
  return ternary(std::move(atRest), std::move(restValue), std::move(value));
}

/// A stage's values as a matrix of atoms (its first 16).
MatrixExprs matrixOf(MayaNodeInputs &in, std::vector<ExprPtr> v) {
  MatrixExprs m;
  for (int k = 0; k < 16; ++k)
    m[k] = in.bind(std::move(v[k]));
  return m;
}

/// The orthonormal rotation of matrix attribute `key`'s 3x3 part, in stages
/// named `name.x`, `.y`, `.z`.
MatrixExprs rotationOf(MayaNodeInputs &in, MatrixAlgebra &A, const std::string &key, const std::string &name) {
  return A.decompose([&](int i) { return readRow(in, key, i); },
                     [&](const std::string &n, const std::function<std::vector<ExprPtr>()> &make) {
                       return in.staged(n, make);
                     },
                     name)
      .rotation;
}

/// The Euler rotation of compound `key` in the rotate order enum `orderKey`
/// ("" for xyz); false with `refusal` when that order is not a constant.
bool eulerOf(MayaNodeInputs &in, MatrixAlgebra &A, const std::string &key, const std::string &orderKey,
             MatrixExprs &out, std::string &refusal) {
  int order = 0;
  if (!orderKey.empty() && !constantEnum(in, orderKey, 5, order, refusal))
    return false;
  out = A.eulerRotation(readVector(in, key), static_cast<RotateOrder>(order));
  return true;
}

/// Target i's local rotation L_i = E(tr_i, tro_i) * E(tjo_i, xyz).
bool targetLocal(MayaNodeInputs &in, MatrixAlgebra &A, unsigned i, MatrixExprs &out, std::string &refusal) {
  MatrixExprs r, jo;
  if (!eulerOf(in, A, targetKey(i, "targetRotate"), targetKey(i, "targetRotateOrder"), r, refusal) ||
      !eulerOf(in, A, targetKey(i, "targetJointOrient"), "", jo, refusal))
    return false;
  out = A.multiply(r, jo);
  return true;
}

/// sum_i w_i v_i / W of per-target vectors.
Vector3Exprs weightedMean(MayaNodeInputs &in, MatrixAlgebra &A, const Targets &t,
                          const std::function<Vector3Exprs(size_t)> &of) {
  const Weights w = weightsOf(in, A, t);
  Vector3Exprs sum{A.number(0), A.number(0), A.number(0)};
  for (size_t n = 0; n < t.index.size(); ++n) {
    Vector3Exprs v = of(n);
    for (int k = 0; k < 3; ++k)
      sum[k] = A.add(std::move(sum[k]), A.mul(clone(*w.weight[n]), std::move(v[k])));
  }
  for (ExprPtr &e : sum)
    e = A.atom(A.div(std::move(e), clone(*w.total)));
  return sum;
}

/// How the targets' rotations blend (interpType 1, 2, 3).
enum class Blend { Average, Shortest, Longest };

/// interpType: what a blend of `targets` rotations by it is, or a refusal.
/// 2 Shortest and 3 Longest slerp; 1 Average sums quaternions (rigc's
/// stated reading, its formula not being documented); 0 No Flip and 4
/// Cache read the previous evaluation or a cache.
bool interpolation(MayaNodeInputs &in, size_t targets, Blend &blend, std::string &refusal) {
  int mode;
  if (!constantEnum(in, "interpType", 4, mode, refusal))
    return false;
  blend = mode == 1 ? Blend::Average : mode == 3 ? Blend::Longest : Blend::Shortest;
  if (mode == 4) {
    refusal = "its .interpType is 4 (Cache), which reads a cached interpolation, state a compiled rig "
              "does not keep";
    return false;
  }
  if (targets < 2)
    return true; // one target: nothing is interpolated
  if (mode == 0) {
    refusal = "its .interpType is 0 (No Flip), which blends from the rotation of the previous "
              "evaluation, state a compiled rig does not keep";
    return false;
  }
  if (mode == 3 && targets > 2) {
    refusal = "its .interpType is 3 (Longest) with more than two targets, which is not documented";
    return false;
  }
  return true;
}

/// readTargets and interpolation for a constraint that blends rotations,
/// and each target's rotate order checked a constant before any stage is built.
bool readRotationTargets(MayaNodeInputs &in, Targets &t, Blend &blend, std::string &refusal) {
  if (!readTargets(in, t, refusal) || !interpolation(in, t.index.size(), blend, refusal))
    return false;
  for (unsigned i : t.index)
    if (int order; !constantEnum(in, targetKey(i, "targetRotateOrder"), 5, order, refusal))
      return false;
  return true;
}

/// Average: sum_i w_i s_i q_i with s_i = -1 where q_0 . q_i < 0, else 1
/// (each q_i on q_0's side), as quaternionRotation takes it: normalized.
std::vector<ExprPtr> weightedQuaternionSum(MayaNodeInputs &in, MatrixAlgebra &A, const Targets &t,
                                           const std::function<std::vector<ExprPtr>(size_t)> &quaternionOf) {
  const Weights w = weightsOf(in, A, t);
  std::vector<ExprPtr> q0 = quaternionOf(0), sum(4);
  for (ExprPtr &e : q0)
    e = in.bind(std::move(e));
  for (int k = 0; k < 4; ++k)
    sum[k] = A.mul(clone(*w.weight[0]), clone(*q0[k]));
  for (size_t n = 1; n < t.index.size(); ++n) {
    std::vector<ExprPtr> q = quaternionOf(n);
    ExprPtr d = A.number(0);
    for (int k = 0; k < 4; ++k) {
      q[k] = in.bind(std::move(q[k]));
      d = A.add(std::move(d), A.mul(clone(*q0[k]), clone(*q[k])));
    }
    ExprPtr side = A.atom(ternary(binary(ast::BinaryOp::Lt, std::move(d), A.number(0)), A.number(-1), A.number(1)));
    ExprPtr weight = A.atom(A.mul(std::move(side), clone(*w.weight[n])));
    for (int k = 0; k < 4; ++k)
      sum[k] = A.add(std::move(sum[k]), A.mul(clone(*weight), clone(*q[k])));
  }
  return sum;
}

/// The blend of the targets' world rotations `world(n)` (a stage each):
/// the one target's rotation, else by `blend`: the weighted quaternion sum
/// (Average), or q = q_0 and, for each further target i, q = slerp(q, q_i,
/// w_i / W) (docs/maya-nodes.md, "Blending rotations").
MatrixExprs blendRotations(MayaNodeInputs &in, MatrixAlgebra &A, const Targets &t, Blend blend,
                           const std::function<std::vector<ExprPtr>(size_t)> &world) {
  if (t.index.size() == 1)
    return matrixOf(in, world(0));
  auto quaternionOf = [&](size_t n) {
    return in.staged("target" + std::to_string(t.index[n]) + ".quaternion",
                     [&] { return toVector(A.quaternion(matrixOf(in, world(n)))); });
  };
  if (blend == Blend::Average) {
    std::vector<ExprPtr> q = in.staged("average", [&] { return weightedQuaternionSum(in, A, t, quaternionOf); });
    std::array<ExprPtr, 4> atoms;
    for (int k = 0; k < 4; ++k)
      atoms[k] = in.bind(std::move(q[k]));
    return A.quaternionRotation(atoms);
  }
  const bool longest = blend == Blend::Longest;
  // Each step reads the one before through its plugs (a stage's values are
  // reads in the function that asks for them).
  std::function<std::vector<ExprPtr>(size_t)> blended = [&](size_t n) {
    if (n == 0)
      return quaternionOf(0);
    return in.staged("blend" + std::to_string(n), [&] {
      std::vector<ExprPtr> a = blended(n - 1), b = quaternionOf(n);
      for (ExprPtr &e : a)
        e = in.bind(std::move(e));
      for (ExprPtr &e : b)
        e = in.bind(std::move(e));
      const Weights w = weightsOf(in, A, t);
      ExprPtr share = A.atom(A.div(clone(*w.weight[n]), clone(*w.total)));
      return toVector(A.slerp(a, b, share, longest));
    });
  };
  std::vector<ExprPtr> q = blended(t.index.size() - 1);
  std::array<ExprPtr, 4> atoms;
  for (int k = 0; k < 4; ++k)
    atoms[k] = in.bind(std::move(q[k]));
  return A.quaternionRotation(atoms);
}

/// The driven object's rotate channel (radians, component `output`) whose
/// world rotation is `offsetWorld()`: E(cr, cro) = offsetWorld() * rot(cpim)
/// * E(cjo, xyz)^-1 (without rot(cpim) when `world` is false: a rotation in
/// the parent's space), Euler angles in cro by the runtime's rule.
ExprPtr drivenRotate(MayaNodeInputs &in, std::string_view output, const std::function<MatrixExprs()> &offsetWorld,
                     std::string &refusal, bool world = true) {
  int order;
  if (!constantEnum(in, "constraintRotateOrder", 5, order, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  std::vector<ExprPtr> r = in.staged("rotate", [&] {
    MatrixExprs jo = A.eulerRotation(readVector(in, "constraintJointOrient"), RotateOrder::XYZ);
    MatrixExprs m = offsetWorld();
    if (world) // else the rotation is in the parent's space already
      m = A.multiply(m, rotationOf(in, A, "constraintParentInverseMatrix", "cpim"));
    m = A.multiply(m, A.transpose(jo));
    return toVector(A.eulerAngles(m, static_cast<RotateOrder>(order)));
  });
  return std::move(r[axis(output)]);
}

/// The driven object's translate channel (component `output`) that puts its
/// rotate pivot at world point `point` (a stage): point * cpim - crp - crt,
/// plus `offset` (point constraint) in its parent's space.
ExprPtr drivenTranslate(MayaNodeInputs &in, std::string_view output,
                        const std::function<Vector3Exprs()> &point, bool offset) {
  MatrixAlgebra A = algebra(in);
  std::vector<ExprPtr> t = in.staged("translate", [&] {
    Vector3Exprs p = transformed(A, point(), readMatrix(in, "constraintParentInverseMatrix"), true);
    Vector3Exprs rp = readVector(in, "constraintRotatePivot"), rt = readVector(in, "constraintRotateTranslate");
    Vector3Exprs o;
    if (offset) {
      o = readVector(in, "offset");
      ExprPtr polarity = in.bind(in.value("constraintOffsetPolarity"));
      for (ExprPtr &e : o)
        e = A.mul(std::move(e), clone(*polarity));
    }
    std::vector<ExprPtr> v;
    for (int k = 0; k < 3; ++k)
      v.push_back(A.sub(A.sub(A.add(std::move(p[k]), o[k] ? std::move(o[k]) : A.number(0)), std::move(rp[k])),
                        std::move(rt[k])));
    return v;
  });
  return std::move(t[axis(output)]);
}

/// tt_i + trp_i + trt_i, in the target's parent space.
Vector3Exprs targetPivotLocal(MayaNodeInputs &in, MatrixAlgebra &A, unsigned i) {
  Vector3Exprs t = readVector(in, targetKey(i, "targetTranslate"));
  Vector3Exprs rp = readVector(in, targetKey(i, "targetRotatePivot"));
  Vector3Exprs rt = readVector(in, targetKey(i, "targetRotateTranslate"));
  Vector3Exprs v;
  for (int k = 0; k < 3; ++k)
    v[k] = A.atom(A.add(A.add(std::move(t[k]), std::move(rp[k])), std::move(rt[k])));
  return v;
}

/// cs_k of scaleConstraint's formula (a stage for the three).
ExprPtr blendedScale(MayaNodeInputs &in, MatrixAlgebra &A, const Targets &t, std::string_view output) {
  auto scaleOf = [&](const std::string &key, const std::string &name) {
    return A.decompose([&](int i) { return readRow(in, key, i); },
                       [&](const std::string &n, const std::function<std::vector<ExprPtr>()> &make) {
                         return in.staged(n, make);
                       },
                       name)
        .scale;
  };
  std::vector<ExprPtr> s = in.staged("scale", [&] {
    std::vector<Vector3Exprs> targets;
    for (unsigned i : t.index) {
      Vector3Exprs world = scaleOf(targetKey(i, "targetParentMatrix"), "target" + std::to_string(i) + ".tpm");
      Vector3Exprs own = readVector(in, targetKey(i, "targetScale"));
      for (int k = 0; k < 3; ++k)
        world[k] = A.atom(A.mul(std::move(own[k]), std::move(world[k])));
      targets.push_back(std::move(world));
    }
    Vector3Exprs parent = scaleOf("constraintParentInverseMatrix", "cpim");
    const Weights w = weightsOf(in, A, t);
    Vector3Exprs offset = readVector(in, "offset");
    std::vector<ExprPtr> v;
    for (int k = 0; k < 3; ++k) {
      ExprPtr mean;
      if (targets.size() == 1) {
        mean = std::move(targets[0][k]);
      } else { // exp(sum_i w_i log S_ik / W)
        ExprPtr sum = A.number(0);
        for (size_t n = 0; n < targets.size(); ++n) {
          std::vector<ExprPtr> arg;
          arg.push_back(std::move(targets[n][k]));
          sum = A.add(std::move(sum), A.mul(clone(*w.weight[n]), A.call("log", std::move(arg))));
        }
        std::vector<ExprPtr> arg;
        arg.push_back(A.div(std::move(sum), clone(*w.total)));
        mean = A.call("exp", std::move(arg));
      }
      v.push_back(A.mul(A.mul(std::move(mean), std::move(parent[k])), std::move(offset[k])));
    }
    return v;
  });
  return std::move(s[axis(output)]);
}

} // namespace

// pointConstraint: ct = (sum_i w_i p_i / W) * cpim + offset * polarity - crp - crt.
ExprPtr pointConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  if (!readTargets(in, t, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  return restOr(in, t, "restTranslate", output, [&] {
    return drivenTranslate(in, output, [&] {
      return weightedMean(in, A, t, [&](size_t n) {
        const unsigned i = t.index[n];
        return transformed(A, targetPivotLocal(in, A, i), readMatrix(in, targetKey(i, "targetParentMatrix")), true);
      });
    }, true);
  });
}

// orientConstraint: E(cr, cro) = E(offset, xyz) * blend(Q_i) * rot(cpim) * E(cjo)^-1.
ExprPtr orientConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  Blend blend;
  if (!readRotationTargets(in, t, blend, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  auto world = [&](size_t n) {
    const unsigned i = t.index[n];
    return in.staged("target" + std::to_string(i) + ".rotation", [&] {
      MatrixExprs local;
      std::string unused;
      targetLocal(in, A, i, local, unused);
      const std::string key = targetKey(i, "targetParentMatrix");
      return toVector(A.multiply(local, rotationOf(in, A, key, "target" + std::to_string(i) + ".tpm")));
    });
  };
  return restOr(in, t, "restRotate", output, [&] {
    return drivenRotate(in, output, [&] {
      MatrixExprs offset;
      std::string unused;
      eulerOf(in, A, "offset", "", offset, unused);
      return A.multiply(offset, blendRotations(in, A, t, blend, world));
    }, refusal);
  });
}

// parentConstraint: ct = (sum_i w_i P_i / W) * cpim - crp - crt;
// E(cr, cro) = blend(Q_i) * rot(cpim) * E(cjo)^-1.
ExprPtr parentConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  Blend blend;
  if (!readRotationTargets(in, t, blend, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  auto local = [&](unsigned i) { // L_i, a stage
    return matrixOf(in, in.staged("target" + std::to_string(i) + ".local", [&] {
      MatrixExprs l;
      std::string unused;
      targetLocal(in, A, i, l, unused);
      return toVector(std::move(l));
    }));
  };
  if (output.starts_with("constraintTranslate"))
    return restOr(in, t, "restTranslate", output, [&] {
      return drivenTranslate(in, output, [&] {
        return weightedMean(in, A, t, [&](size_t n) {
          const unsigned i = t.index[n];
          Vector3Exprs offset = transformed(A, readVector(in, targetKey(i, "targetOffsetTranslate")), local(i), false);
          Vector3Exprs pivot = targetPivotLocal(in, A, i);
          for (int k = 0; k < 3; ++k)
            pivot[k] = A.atom(A.add(std::move(pivot[k]), std::move(offset[k])));
          return transformed(A, pivot, readMatrix(in, targetKey(i, "targetParentMatrix")), true);
        });
      }, false);
    });
  auto world = [&](size_t n) {
    const unsigned i = t.index[n];
    return in.staged("target" + std::to_string(i) + ".rotation", [&] {
      MatrixExprs offset;
      std::string unused;
      eulerOf(in, A, targetKey(i, "targetOffsetRotate"), targetKey(i, "targetRotateOrder"), offset, unused);
      MatrixExprs m = A.multiply(offset, local(i));
      const std::string key = targetKey(i, "targetParentMatrix");
      return toVector(A.multiply(m, rotationOf(in, A, key, "target" + std::to_string(i) + ".tpm")));
    });
  };
  return restOr(in, t, "restRotate", output, [&] {
    return drivenRotate(in, output, [&] { return blendRotations(in, A, t, blend, world); }, refusal);
  });
}

// scaleConstraint: cs_k = (prod_i S_ik^(w_i / W)) * scale_k(cpim) * offset_k
// with S_i = ts_i * scale(tpm_i) (a weighted geometric mean).
ExprPtr scaleConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  if (!readTargets(in, t, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  return restOr(in, t, "restScale", output, [&] { return blendedScale(in, A, t, output); });
}

// aimConstraint's frames, its worldUpType none and its scene up axis.
namespace {

/// Below these a direction is taken as none (docs/maya-nodes.md, "Constraint
/// modes", degenerate aims): a target closer to the pivot than 1e-4 (|d|^2 < 1e-8), and a
/// second vector whose part orthogonal to the first is within 1e-4 of its
/// length, well above float32's noise in a difference of parallel vectors.
constexpr double kShortSquared = 1e-8;
constexpr double kParallelSquared = 1e-8;

/// |x|, an atom.
ExprPtr absOf(MatrixAlgebra &A, const ExprPtr &x) {
  std::vector<ExprPtr> arg;
  arg.push_back(clone(*x));
  return A.atom(A.call("abs", std::move(arg)));
}

/// For unit x: the first unit axis e_k (X, then Y, then Z) with |x_k| < 0.6
/// (one always is: three components of 0.6 or more would make |x| > 1), made
/// orthogonal to x: e_k - x_k x, of length 0.8 or more. A fixed order with a
/// margin, so float32 noise in an axis-aligned x (the usual degenerate aim)
/// cannot change the axis, as "the smallest |x_k|" would between two zeros.
Vector3Exprs fallbackPerpendicular(MatrixAlgebra &A, const Vector3Exprs &x) {
  auto small = [&](int k) { return binary(ast::BinaryOp::Lt, absOf(A, x[k]), A.number(0.6)); };
  ExprPtr e[3];
  e[0] = A.atom(ternary(small(0), A.number(1), A.number(0)));
  e[1] = A.atom(ternary(small(0), A.number(0), ternary(small(1), A.number(1), A.number(0))));
  e[2] = A.atom(A.sub(A.sub(A.number(1), clone(*e[0])), clone(*e[1])));
  ExprPtr along = A.atom(A.dot3(e, x.data()));
  Vector3Exprs v;
  for (int k = 0; k < 3; ++k)
    v[k] = A.atom(A.sub(clone(*e[k]), A.mul(clone(*along), clone(*x[k]))));
  return v;
}

/// `v`, or `instead` where `degenerate` (a condition atom), per component.
Vector3Exprs chosen(MatrixAlgebra &A, const ExprPtr &degenerate, const Vector3Exprs &instead, const Vector3Exprs &v) {
  Vector3Exprs r;
  for (int k = 0; k < 3; ++k)
    r[k] = A.atom(ternary(clone(*degenerate), clone(*instead[k]), clone(*v[k])));
  return r;
}

/// Three values of a stage, each bound in the function being built.
Vector3Exprs vectorOf(MayaNodeInputs &in, std::vector<ExprPtr> v) {
  return {in.bind(std::move(v[0])), in.bind(std::move(v[1])), in.bind(std::move(v[2]))};
}

/// The orthonormal frame of rows x', y', x' x y' with x' = x / |x| and y'
/// = y made orthogonal to x', normalized. Where y is (within 1e-4) along x
/// or zero, y' is fallbackPerpendicular(x') instead. x' and y' before its
/// normalization are stages `name.x`, `name.y` (the bytecode is a tree: a
/// choice between vectors, normalized, would unfold each use).
MatrixExprs aimFrame(MayaNodeInputs &in, MatrixAlgebra &A, const std::string &name,
                     const std::function<Vector3Exprs()> &x, const std::function<Vector3Exprs()> &y) {
  auto unitX = [&] { return vectorOf(in, in.staged(name + ".x", [&] { return toVector(normalized(A, x())); })); };
  Vector3Exprs second = vectorOf(in, in.staged(name + ".y", [&] {
    Vector3Exprs a = unitX(), up = y();
    ExprPtr along = A.atom(A.dot3(up.data(), a.data()));
    Vector3Exprs v;
    for (int k = 0; k < 3; ++k)
      v[k] = A.atom(A.sub(clone(*up[k]), A.mul(clone(*along), clone(*a[k]))));
    ExprPtr parallel = A.atom(binary(ast::BinaryOp::Le, A.dot3(v.data(), v.data()),
                                     A.mul(A.number(kParallelSquared), A.dot3(up.data(), up.data()))));
    return toVector(chosen(A, parallel, fallbackPerpendicular(A, a), v));
  }));
  Vector3Exprs a = unitX(), b = normalized(A, second), c = cross(A, a, b);
  MatrixExprs m = A.identity();
  for (int k = 0; k < 3; ++k) {
    m[k] = std::move(a[k]);
    m[4 + k] = std::move(b[k]);
    m[8 + k] = std::move(c[k]);
  }
  return m;
}

/// worldUpType none: the least rotation taking a' = a / |a| to d' = d / |d|
/// (the great-circle one, no twist about it): q = (a' x h, a' . h) with h
/// the unit bisector of a' and d'; where d' is (within 1e-4) opposite a', h
/// is fallbackPerpendicular(a'), a half turn about a' x h. a', d' and the
/// bisector before its normalization are stages `none.ad`, `none.h`.
MatrixExprs greatCircle(MayaNodeInputs &in, MatrixAlgebra &A, const std::function<Vector3Exprs()> &a,
                        const std::function<Vector3Exprs()> &d) {
  auto units = [&] {
    std::vector<ExprPtr> v = in.staged("none.ad", [&] {
      std::vector<ExprPtr> r = toVector(normalized(A, a()));
      for (ExprPtr &e : normalized(A, d()))
        r.push_back(std::move(e));
      return r;
    });
    for (ExprPtr &e : v)
      e = in.bind(std::move(e));
    return v;
  };
  Vector3Exprs bisector = vectorOf(in, in.staged("none.h", [&] {
    std::vector<ExprPtr> v = units();
    Vector3Exprs ua{clone(*v[0]), clone(*v[1]), clone(*v[2])}, m;
    for (int k = 0; k < 3; ++k)
      m[k] = A.atom(A.add(clone(*v[k]), clone(*v[3 + k])));
    ExprPtr opposite = A.atom(binary(ast::BinaryOp::Lt, A.dot3(m.data(), m.data()), A.number(kShortSquared)));
    return toVector(chosen(A, opposite, fallbackPerpendicular(A, ua), m));
  }));
  std::vector<ExprPtr> v = units();
  Vector3Exprs ua{std::move(v[0]), std::move(v[1]), std::move(v[2])};
  Vector3Exprs h = normalized(A, bisector), axis = cross(A, ua, h);
  std::array<ExprPtr, 4> q{std::move(axis[0]), std::move(axis[1]), std::move(axis[2]), A.atom(A.dot3(ua.data(), h.data()))};
  return A.quaternionRotation(q);
}

/// The scene's up axis for worldUpType scene, (0, 1, 0) or (0, 0, 1): Maya
/// keeps a scene's up axis in a script node `upAxisScriptNode` whose
/// before-script runs `upAxis -ax "z"` (or "y"); a scene without one is Y
/// up, the preferences' default. False with `refusal` when the node's
/// script names neither.
bool sceneUp(const MayaScene &scene, Vector3Exprs &up, MatrixAlgebra &A, std::string &refusal) {
  bool z = false;
  auto [first, last] = scene.byName.equal_range("upAxisScriptNode");
  for (auto it = first; it != last; ++it) {
    const MayaNode &n = scene.nodes[it->second];
    if (n.type != "script")
      continue;
    const MayaSetAttr *before = n.lastSet("b", "before");
    const std::string text = before && !before->values.empty() ? before->values[0].text : "";
    z = text.find("upAxis -ax \"z\"") != std::string::npos;
    if (!z && text.find("upAxis -ax \"y\"") == std::string::npos) {
      refusal = "its .worldUpType is 0 (scene), and the scene's upAxisScriptNode runs neither upAxis -ax \"y\" "
                "nor upAxis -ax \"z\", which is where rigc reads the scene's up axis";
      return false;
    }
  }
  up = {A.number(0), A.number(z ? 0 : 1), A.number(z ? 1 : 0)};
  return true;
}

} // namespace

// aimConstraint, in the driven object's parent space: d = P * cpim - (ct +
// crp + crt) toward the target point P, or the aimVector where |d| < 1e-4;
// the up direction w by worldUpType (0 scene: the scene's up axis * cpim
// as a vector; 1 object: pos(wum) * cpim - (ct + crp + crt); 2
// objectrotation: (wu * wum) * cpim as a vector; 3 vector: wu * cpim as a
// vector); frames A = aimFrame(aimVector, upVector), B = aimFrame(d, w);
// E(cr, cro) = E(offset, xyz) * A^T * B * E(cjo, xyz)^-1, with
// greatCircle(a', d') for A^T * B under 4 none.
ExprPtr aimConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  if (!readTargets(in, t, refusal))
    return nullptr;
  int up;
  if (!in.given("worldUpType")) {
    refusal = "its .worldUpType is not set, and aimConstraint's default for it is not documented";
    return nullptr;
  }
  if (!constantEnum(in, "worldUpType", 4, up, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  Vector3Exprs sceneAxis;
  if (up == 0 && !sceneUp(in.scene(), sceneAxis, A, refusal))
    return nullptr;
  // Stages: the aim and up directions, then the frame they make (the
  // bytecode is a tree; a normalization of a product of matrices unfolds).
  auto directions = [&] {
    return in.staged("directions", [&] {
      auto pivotOf = [&] { // ct + crp + crt
        Vector3Exprs pivot = readVector(in, "constraintTranslate");
        Vector3Exprs rp = readVector(in, "constraintRotatePivot"), rt = readVector(in, "constraintRotateTranslate");
        for (int k = 0; k < 3; ++k)
          pivot[k] = A.atom(A.add(A.add(std::move(pivot[k]), std::move(rp[k])), std::move(rt[k])));
        return pivot;
      };
      auto fromPivot = [&](Vector3Exprs p, const Vector3Exprs &from) {
        for (int k = 0; k < 3; ++k)
          p[k] = A.atom(A.sub(std::move(p[k]), clone(*from[k])));
        return p;
      };
      // d, a stage of its own: the choice below reads each of its elements
      // three times (|d|^2 and the value), and each is a product of the
      // targets' matrices (the bytecode is a tree: 1,081 bytes per output).
      Vector3Exprs d = vectorOf(in, in.staged("aimDirection", [&] { // reads its inputs itself
        return toVector(fromPivot(transformed(A, weightedMean(in, A, t, [&](size_t n) {
          const unsigned i = t.index[n];
          return transformed(A, targetPivotLocal(in, A, i), readMatrix(in, targetKey(i, "targetParentMatrix")), true);
        }), readMatrix(in, "constraintParentInverseMatrix"), true), pivotOf()));
      }));
      ExprPtr atPivot = A.atom(binary(ast::BinaryOp::Lt, A.dot3(d.data(), d.data()), A.number(kShortSquared)));
      std::vector<ExprPtr> v = toVector(chosen(A, atPivot, readVector(in, "aimVector"), d));
      if (up == 4)
        return v; // no up direction
      MatrixExprs cpim = readMatrix(in, "constraintParentInverseMatrix");
      Vector3Exprs pivot = pivotOf();
      MatrixExprs upMatrix = readMatrix(in, "worldUpMatrix");
      Vector3Exprs origin{clone(*upMatrix[12]), clone(*upMatrix[13]), clone(*upMatrix[14])};
      Vector3Exprs w = up == 1   ? fromPivot(transformed(A, origin, cpim, true), pivot)
                       : up == 0 ? transformed(A, sceneAxis, cpim, false)
                                 : transformed(A, up == 2 ? transformed(A, readVector(in, "worldUpVector"), upMatrix, false)
                                                          : readVector(in, "worldUpVector"),
                                               cpim, false);
      for (ExprPtr &e : w)
        v.push_back(std::move(e));
      return v;
    });
  };
  auto aimed = [&] {
    return matrixOf(in, in.staged("frame", [&] {
      auto part = [&](int first) {
        return [&directions, first, &in] {
          std::vector<ExprPtr> v = directions();
          return Vector3Exprs{in.bind(std::move(v[first])), in.bind(std::move(v[first + 1])),
                              in.bind(std::move(v[first + 2]))};
        };
      };
      if (up == 4)
        return toVector(greatCircle(in, A, [&] { return readVector(in, "aimVector"); }, part(0)));
      return toVector(aimFrame(in, A, "aim", part(0), part(3)));
    }));
  };
  return restOr(in, t, "restRotate", output, [&] {
    return drivenRotate(in, output, [&] {
      MatrixExprs offset;
      std::string unused;
      eulerOf(in, A, "offset", "", offset, unused);
      if (up == 4)
        return A.multiply(offset, aimed());
      MatrixExprs local = aimFrame(in, A, "local", [&] { return readVector(in, "aimVector"); },
                                   [&] { return readVector(in, "upVector"); });
      MatrixExprs aim = A.multiply(A.transpose(local), aimed());
      return A.multiply(offset, aim);
    }, refusal, false);
  });
}

} // namespace rigc::frontend::constraints
