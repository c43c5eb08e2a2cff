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
// w_i / W. docs/maya-nodes.md, "Constraints", gives each formula's source.
//
// Every value several outputs read (a target's rotation, its quaternion, a
// step of the blend, the driven object's rotation) is a stage of its own,
// so the trees stay small (MayaNodeInputs::staged).
//
//===----------------------------------------------------------------------===//
#include "frontend/MayaConstraints.h"

#include "frontend/MayaMatrix.h"
#include "frontend/MayaMatrixNodes.h"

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

/// The targets of a constraint (the element indices of `.target`).
struct Targets {
  std::vector<unsigned> index;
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

/// False, with `refusal`, when there is no target or the weights are
/// constants that sum to 0 (Maya then shows the rest position, or nothing
/// its sources document) or one is negative (below the alias's `-min 0`).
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
  if (constant && sum == 0) {
    refusal = "its target weights sum to 0, where Maya holds the rest position (enableRestPosition), "
              "which rigc does not compile";
    return false;
  }
  return true;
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

/// interpType: what a blend of `targets` rotations by it is, or a refusal.
/// 2 Shortest and 3 Longest slerp; 1 Average's formula is not documented;
/// 0 No Flip and 4 Cache read the previous evaluation or a cache.
bool interpolation(MayaNodeInputs &in, size_t targets, bool &longest, std::string &refusal) {
  int mode;
  if (!constantEnum(in, "interpType", 4, mode, refusal))
    return false;
  longest = mode == 3;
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
  if (mode == 1) {
    refusal = "its .interpType is 1 (Average) with more than one target, and Maya's formula for that "
              "average is not documented (2, Shortest, is)";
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
bool readRotationTargets(MayaNodeInputs &in, Targets &t, bool &longest, std::string &refusal) {
  if (!readTargets(in, t, refusal) || !interpolation(in, t.index.size(), longest, refusal))
    return false;
  for (unsigned i : t.index)
    if (int order; !constantEnum(in, targetKey(i, "targetRotateOrder"), 5, order, refusal))
      return false;
  return true;
}

/// The blend of the targets' world rotations `world(n)` (a stage each):
/// the one target's rotation, else q = q_0 and, for each further target i,
/// q = slerp(q, q_i, w_i / W) (docs/maya-nodes.md, "Blending rotations").
MatrixExprs blendRotations(MayaNodeInputs &in, MatrixAlgebra &A, const Targets &t, bool longest,
                           const std::function<std::vector<ExprPtr>(size_t)> &world) {
  if (t.index.size() == 1)
    return matrixOf(in, world(0));
  auto quaternionOf = [&](size_t n) {
    return in.staged("target" + std::to_string(t.index[n]) + ".quaternion",
                     [&] { return toVector(A.quaternion(matrixOf(in, world(n)))); });
  };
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

} // namespace

// pointConstraint: ct = (sum_i w_i p_i / W) * cpim + offset * polarity - crp - crt.
ExprPtr pointConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  if (!readTargets(in, t, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
  return drivenTranslate(in, output, [&] {
    return weightedMean(in, A, t, [&](size_t n) {
      const unsigned i = t.index[n];
      return transformed(A, targetPivotLocal(in, A, i), readMatrix(in, targetKey(i, "targetParentMatrix")), true);
    });
  }, true);
}

// orientConstraint: E(cr, cro) = E(offset, xyz) * blend(Q_i) * rot(cpim) * E(cjo)^-1.
ExprPtr orientConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  bool longest;
  if (!readRotationTargets(in, t, longest, refusal))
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
  return drivenRotate(in, output, [&] {
    MatrixExprs offset;
    std::string unused;
    eulerOf(in, A, "offset", "", offset, unused);
    return A.multiply(offset, blendRotations(in, A, t, longest, world));
  }, refusal);
}

// parentConstraint: ct = (sum_i w_i P_i / W) * cpim - crp - crt;
// E(cr, cro) = blend(Q_i) * rot(cpim) * E(cjo)^-1.
ExprPtr parentConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  bool longest;
  if (!readRotationTargets(in, t, longest, refusal))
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
  return drivenRotate(in, output, [&] { return blendRotations(in, A, t, longest, world); }, refusal);
}

// scaleConstraint: cs_k = (prod_i S_ik^(w_i / W)) * scale_k(cpim) * offset_k
// with S_i = ts_i * scale(tpm_i) (a weighted geometric mean).
ExprPtr scaleConstraint(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  Targets t;
  if (!readTargets(in, t, refusal))
    return nullptr;
  MatrixAlgebra A = algebra(in);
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

// aimConstraint, in the driven object's parent space: d = P * cpim - (ct +
// crp + crt) toward the target point P; the up direction w by worldUpType
// (1 object: pos(wum) * cpim - (ct + crp + crt); 2 objectrotation:
// (wu * wum) * cpim as a vector; 3 vector: wu * cpim as a vector); frames
// A = rows(a', u', a' x u') of the aim and up vectors and B = rows(d', w',
// d' x w') (each second row made orthogonal to the first, both normalized);
// E(cr, cro) = E(offset, xyz) * A^T * B * E(cjo, xyz)^-1.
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
  if (up == 0 || up == 4) {
    refusal = up == 0 ? "its .worldUpType is 0 (scene), whose up axis rigc does not read from the scene"
                      : "its .worldUpType is 4 (none), which keeps the previous evaluation's twist, state a "
                        "compiled rig does not keep";
    return nullptr;
  }
  MatrixAlgebra A = algebra(in);
  // An orthonormal frame of rows (x, y orthogonalized, x cross y).
  auto frame = [&](const Vector3Exprs &x, const Vector3Exprs &y) {
    Vector3Exprs a = normalized(A, x);
    ExprPtr along = A.atom(A.dot3(y.data(), a.data()));
    Vector3Exprs v;
    for (int k = 0; k < 3; ++k)
      v[k] = A.atom(A.sub(clone(*y[k]), A.mul(clone(*along), clone(*a[k]))));
    Vector3Exprs b = normalized(A, v), c = cross(A, a, b);
    MatrixExprs m = A.identity();
    for (int k = 0; k < 3; ++k) {
      m[k] = std::move(a[k]);
      m[4 + k] = std::move(b[k]);
      m[8 + k] = std::move(c[k]);
    }
    return m;
  };
  // Stages: the aim and up directions, then the frame they make (the
  // bytecode is a tree; a normalization of a product of matrices unfolds).
  auto directions = [&] {
    return in.staged("directions", [&] {
      MatrixExprs cpim = readMatrix(in, "constraintParentInverseMatrix");
      Vector3Exprs pivot = readVector(in, "constraintTranslate");
      Vector3Exprs rp = readVector(in, "constraintRotatePivot"), rt = readVector(in, "constraintRotateTranslate");
      for (int k = 0; k < 3; ++k)
        pivot[k] = A.atom(A.add(A.add(std::move(pivot[k]), std::move(rp[k])), std::move(rt[k])));
      auto fromPivot = [&](Vector3Exprs p) {
        for (int k = 0; k < 3; ++k)
          p[k] = A.atom(A.sub(std::move(p[k]), clone(*pivot[k])));
        return p;
      };
      Vector3Exprs d = fromPivot(transformed(A, weightedMean(in, A, t, [&](size_t n) {
        const unsigned i = t.index[n];
        return transformed(A, targetPivotLocal(in, A, i), readMatrix(in, targetKey(i, "targetParentMatrix")), true);
      }), cpim, true));
      MatrixExprs upMatrix = readMatrix(in, "worldUpMatrix");
      Vector3Exprs origin{clone(*upMatrix[12]), clone(*upMatrix[13]), clone(*upMatrix[14])};
      Vector3Exprs w = up == 1 ? fromPivot(transformed(A, origin, cpim, true))
                               : transformed(A, up == 2 ? transformed(A, readVector(in, "worldUpVector"), upMatrix, false)
                                                        : readVector(in, "worldUpVector"),
                                             cpim, false);
      std::vector<ExprPtr> v = toVector(std::move(d));
      for (ExprPtr &e : w)
        v.push_back(std::move(e));
      return v;
    });
  };
  auto aimed = [&] {
    return matrixOf(in, in.staged("frame", [&] {
      std::vector<ExprPtr> v = directions();
      Vector3Exprs d, w;
      for (int k = 0; k < 3; ++k) {
        d[k] = in.bind(std::move(v[k]));
        w[k] = in.bind(std::move(v[3 + k]));
      }
      return toVector(frame(d, w));
    }));
  };
  return drivenRotate(in, output, [&] {
    MatrixExprs offset;
    std::string unused;
    eulerOf(in, A, "offset", "", offset, unused);
    MatrixExprs aim = A.multiply(A.transpose(frame(readVector(in, "aimVector"), readVector(in, "upVector"))), aimed());
    return A.multiply(offset, aim);
  }, refusal, false);
}

} // namespace rigc::frontend::constraints
