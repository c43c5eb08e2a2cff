"""examples/world/world.ma's helpers computed independently of rigc, in double precision, from
the constraints' and nodes' documented meaning (docs/maya-nodes.md gives the sources), then
compared with every matrix `rigc pose` printed: argv[1] the pose frame (the arm's world
matrices), argv[2] rigc's output. Nothing here follows rigc's own formulas: rotations blend along
the rotation group's geodesic (axis and angle of the relative rotation, which is the shorter-arc
quaternion slerp), a parentConstraint's target is a parent (the offset is a point in the
target's space), a scale is the length of a world matrix's row, a decomposed-and-recomposed
matrix is the matrix itself. Tolerance 1e-4 of max(1, |value|): float32 accuracy over a few
dozen roundings of trigonometry and square roots, and gimbal lock (where float32's asin of a
value within one ulp of 1 loses about 3e-4 rad of the outer angles, whose sum the matrix keeps)."""
import json, math, sys

from mat4 import mul, inv, T, S, Rx, Ry, Rz  # test/pose/Inputs/mat4.py

frame_path, out_path = sys.argv[1:3]
W = {k: [v[0:4], v[4:8], v[8:12], v[12:16]] for k, v in json.load(open(frame_path)).items()}
got = json.load(open(out_path))["joints"]


def row(m, i): return m[i][:3]
def length(v): return math.sqrt(sum(x * x for x in v))
def rot(m):  # the rotation of a world matrix whose rows are orthogonal (no shear): rows normalized
    r = [[x / length(row(m, i)) for x in row(m, i)] + [0] for i in range(3)]
    return r + [[0, 0, 0, 1]]
def pos(m): return m[3][:3]
def point(p, m): return [sum(p[i] * m[i][j] for i in range(3)) + m[3][j] for j in range(3)]
def vector(p, m): return [sum(p[i] * m[i][j] for i in range(3)) for j in range(3)]
def place(r, p): return [r[0][:3] + [0], r[1][:3] + [0], r[2][:3] + [0], list(p) + [1]]
def transpose(m): return [[m[j][i] for j in range(4)] for i in range(4)]
def E(x, y, z): return mul(mul(Rx(x), Ry(y)), Rz(z))  # rotate order xyz: X first
def mean(points, weights):
    return [sum(w * p[k] for p, w in zip(points, weights)) / sum(weights) for k in range(3)]


def geodesic(a, b, t):
    """The rotation a fraction t of the way from a to b along the shorter arc:
    a * D^t with D = a^T b, D^t by Rodrigues from D's axis and angle."""
    d = mul(transpose(a), b)
    c = max(-1.0, min(1.0, (d[0][0] + d[1][1] + d[2][2] - 1) / 2))
    theta = math.acos(c)
    if theta < 1e-12:
        return a
    k = [[(d[i][j] - d[j][i]) / (2 * math.sin(theta)) for j in range(3)] for i in range(3)]
    k2 = [[sum(k[i][m] * k[m][j] for m in range(3)) for j in range(3)] for i in range(3)]
    s, v = math.sin(t * theta), 1 - math.cos(t * theta)
    p = [[(1 if i == j else 0) + s * k[i][j] + v * k2[i][j] for j in range(3)] + [0] for i in range(3)]
    return mul(a, p + [[0, 0, 0, 1]])


want = {}
root = W["root"]
# pointConstraint: elbow (weight 1) and wrist (alias w2 = 3); the target point is the weighted
# mean of the targets' world pivots; offset (0, 2, 0) in h_point's parent (root) space.
P = mean([pos(W["elbow"]), pos(W["wrist"])], [1, 3])
want["h_point"] = place(root, [p + o for p, o in zip(P, vector([0, 2, 0], root))])
# orientConstraint, Shortest: halfway between shoulder's and wrist's world rotations, then the
# offset (0, 0, 10) in the constrained object's space; h_orient stays at root's origin.
want["h_orient"] = place(mul(Rz(10), geodesic(rot(W["shoulder"]), rot(W["wrist"]), 0.5)), pos(root))
# parentConstraint: as a child of each target with the stored offsets (tot a point and tor a
# rotation in the target's space), blended by weights 2 and 1.
tot, tor = [[3, 1, 0], [0, 0, 2]], [E(0, 20, 0), E(0, 0, -30)]
targets = [W["shoulder"], W["elbow"]]
P = mean([point(o, t) for o, t in zip(tot, targets)], [2, 1])
Q = [mul(r, rot(t)) for r, t in zip(tor, targets)]
want["h_parent"] = place(geodesic(Q[0], Q[1], 1 / 3), P)
# scaleConstraint: the weighted geometric mean of the targets' world scales (weights 1 and 1),
# times the offset (1, 1, 2); h_scale keeps its bind translate (0, -5, 0) under root.
s = [math.sqrt(length(row(W["elbow"], k)) * length(row(W["wrist"], k))) * o for k, o in enumerate([1, 1, 2])]
want["h_scale"] = mul(S(*s), mul(T(0, -5, 0), root))
# aimConstraint: X toward the mean of elbow and wrist, Y as close as it goes to the shoulder's
# origin (worldUpType object), from h_aim's pivot (0, 0, 3) under root; offset (0, 0, 15).
def frame(x, y):
    x = [v / length(x) for v in x]
    y = [a - sum(p * q for p, q in zip(y, x)) * b for a, b in zip(y, x)]
    y = [v / length(y) for v in y]
    z = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]
    return [x + [0], y + [0], z + [0], [0, 0, 0, 1]]
pivot = point([0, 0, 3], root)
aim = [p - c for p, c in zip(mean([pos(W["elbow"]), pos(W["wrist"])], [1, 1]), pivot)]
up = [p - c for p, c in zip(pos(W["shoulder"]), pivot)]
want["h_aim"] = place(mul(Rz(15), frame(aim, up)), pivot)
# decomposeMatrix of wrist.wm in each rotate order, recomposed by each helper: wrist's matrix.
for k in range(6):
    want["h_dm%d" % k] = W["wrist"]
# multMatrix (wrist.wm * shoulder.wim) through decomposeMatrix: wrist relative to shoulder.
want["h_rel"] = mul(W["wrist"], inv(W["shoulder"]))

# --- Constraint modes (issue 19 §3; examples/world/README.md, "Constraint modes") -------------
# Worked in the helpers' parent space (root's), where the aim rules are stated, then taken to
# world space; rotations as axis and angle (Rodrigues), quaternions only where Average sums them.
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def crossed(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def unit(v): return [x / length(v) for x in v]
def turn(n, angle):  # the rotation by `angle` (radians) about unit n: row i is the image of e_i
    rows = []
    for i in range(3):
        e = [1.0 if k == i else 0.0 for k in range(3)]
        ne = crossed(n, e)
        rows.append([e[k] * math.cos(angle) + ne[k] * math.sin(angle) + n[k] * n[i] * (1 - math.cos(angle))
                     for k in range(3)] + [0])
    return rows + [[0, 0, 0, 1]]
def quat(r):  # the unit quaternion (x, y, z, w) of a rotation, from its angle and axis
    angle = math.acos(max(-1.0, min(1.0, (r[0][0] + r[1][1] + r[2][2] - 1) / 2)))
    # The column-vector matrix is r's transpose: its skew part gives the axis times 2 sin(angle).
    v = [r[1][2] - r[2][1], r[2][0] - r[0][2], r[0][1] - r[1][0]]
    n = unit(v) if length(v) > 1e-12 else [1.0, 0.0, 0.0]
    return [x * math.sin(angle / 2) for x in n] + [math.cos(angle / 2)]
def from_quat(q):
    v, w = q[:3], q[3]
    return turn(unit(v), 2 * math.atan2(length(v), w)) if length(v) > 1e-15 else T(0, 0, 0)  # no turn
def average(rotations, weights):  # Average: sum of w_i q_i, each on q_0's side, normalized
    qs = [quat(r) for r in rotations]
    total = [0.0] * 4
    for q, w in zip(qs, weights):
        side = -1 if dot(q, qs[0]) < 0 else 1
        total = [t + side * w * x for t, x in zip(total, q)]
    return from_quat([x / length(total) for x in total])
def in_root(v): return vector(v, transpose(rot(root)))  # a world direction in root's space
def fallback(x):  # the first axis along which unit x has less than 0.6, made orthogonal to x
    k = next(i for i in range(3) if abs(x[i]) < 0.6)
    return [(1.0 if i == k else 0.0) - x[k] * x[i] for i in range(3)]
def frame_of(x, y):  # rows x', y' (y made orthogonal; the fallback axis when y is along x), x' y'
    x = unit(x)
    v = [a - dot(y, x) * b for a, b in zip(y, x)]
    v = unit(fallback(x) if dot(v, v) <= 1e-8 * dot(y, y) else v)
    return [x + [0], v + [0], crossed(x, v) + [0], [0, 0, 0, 1]]
def aim_scene(ct, targets, weights):  # aimVector X, upVector Y: the frame of d and the scene's Y
    pivot = point(ct, root)
    d = in_root([p - c for p, c in zip(mean([pos(W[t]) for t in targets], weights), pivot)])
    return place(mul(frame_of(d, in_root([0, 1, 0])), rot(root)), pivot)
want["h_aim_scene"] = aim_scene([0, 0, -3], ["elbow", "wrist"], [1, 2])
# In pose-extended-y90.json the elbow is straight above h_aim_up: d and the up are parallel.
want["h_aim_up"] = aim_scene([10, 0, 0], ["elbow"], [1])
# worldUpType none: the rotation about a x d by the angle between them (a = (0, 0, 1)).
pivot = point([0, -2, 0], root)
d = unit(in_root([p - c for p, c in zip(mean([pos(W["elbow"]), pos(W["wrist"])], [1, 1]), pivot)]))
a = [0.0, 0.0, 1.0]
want["h_aim_none"] = place(mul(turn(unit(crossed(a, d)), math.acos(dot(a, d))), rot(root)), pivot)
want["h_orient_avg"] = place(average([rot(W["shoulder"]), rot(W["wrist"])], [1, 3]), pos(root))
P = mean([point([0, 2, 0], W["shoulder"]), point([1, 0, 0], W["elbow"])], [1, 3])
want["h_parent_avg"] = place(average([mul(E(0, 0, 45), rot(W["shoulder"])), mul(E(30, 0, 0), rot(W["elbow"]))],
                                     [1, 3]), P)
# h_rest: both weights are 1 where wrist.sx (its world scale: its parents' are 1) > 1.5, else 0.
s = 1 if length(row(W["wrist"], 0)) > 1.5 else 0
if s == 0:  # the rest position: h_rest's channels t (2, -3, 1), r (0, 45, 0) under root
    want["h_rest"] = mul(mul(Ry(45), T(2, -3, 1)), root)
else:
    want["h_rest"] = place(geodesic(rot(W["shoulder"]), rot(W["elbow"]), 0.5),
                           mean([pos(W["shoulder"]), pos(W["elbow"])], [s, s]))
# --- end of the constraint modes ---------------------------------------------------------------

def check(helpers):
    """Prints each matrix element of `helpers` that rigc's is off by more than the tolerance;
    exits 1 if there is one."""
    bad = 0
    for name, m in helpers.items():
        flat = [x for r in m for x in r]
        for k, (g, w) in enumerate(zip(got[name], flat)):
            if abs(g - w) > 1e-4 * max(1.0, abs(w)):
                print(f"{name}[{k}]: got {g}, want {w}")
                bad += 1
    if bad:
        sys.exit(1)


check(want)
print(f"{len(want)} helpers match the independent computation")


# --- Utility and matrix nodes: world.ma's block of that name, on the same frames and tolerance.
# Each helper is a joint at the top, so its world matrix is S * R * T of the channels the nodes
# write; the nodes' formulas are docs/maya-nodes.md's (Matrices, Node types), written out here.
def sub3(a, b): return [x - y for x, y in zip(a, b)]
def dot3(a, b): return sum(x * y for x, y in zip(a, b))
def cross3(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def lerp(a, b, t): return [x * (1 - t) + y * t for x, y in zip(a, b)]
def euler_xyz(r):  # degrees: y = asin(-R02), x = atan2(R12, R22), z = atan2(R01, R00) (row vectors)
    return [math.degrees(v) for v in (math.atan2(r[1][2], r[2][2]), math.asin(-r[0][2]), math.atan2(r[0][1], r[0][0]))]
def turning(a, b):
    """The rotation (row vectors) by the angle between a and b about a x b: a * R is along b.
    Rodrigues: the column-vector I + sin K + (1 - cos) K^2, transposed."""
    k, c = cross3(unit(a), unit(b)), dot3(unit(a), unit(b))
    s = length(k)
    if s < 1e-12:  # parallel (no antiparallel pair in these frames): no rotation
        return T(0, 0, 0)
    k = [x / s for x in k]
    K = [[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]]
    K2 = [[sum(K[i][m] * K[m][j] for m in range(3)) for j in range(3)] for i in range(3)]
    M = [[(1 if i == j else 0) + s * K[i][j] + (1 - c) * K2[i][j] for j in range(3)] for i in range(3)]
    return [[M[j][i] for j in range(3)] + [0] for i in range(3)] + [[0, 0, 0, 1]]


sh, el, wr = W["shoulder"], W["elbow"], W["wrist"]
nodes = {}
# composeMatrix of dm1's channels is the wrist's matrix again; inverseMatrix inverts it.
nodes["h_compose"] = inv(wr)
# The wrist's unit axes as rows (its rotation), transposed, at the elbow's point (1, 0, 0).
nodes["h_axes"] = place(transpose(rot(wr)), point([1, 0, 0], el))
nodes["h_point_product"] = T(*point([1, 2, 0], el))
nodes["h_normal"] = T(*unit(pos(el)))
distance = length(sub3(pos(wr), pos(sh)))
nodes["h_distance"] = T(distance * 0.5, distance / 20, distance - 20)
dot = dot3(unit(row(sh, 1)), unit(row(wr, 0)))
chosen = distance * 0.5 if distance < 19.99 else dot  # floatCondition: condition ? floatA : floatB
nodes["h_scalars"] = T(0.25 * distance + 2 * dot, chosen, dot)
v1, v2 = [1, 2, 3], row(wr, 0)
angle = math.degrees(math.acos(dot3(unit(v1), unit(v2))))
nodes["h_angle"] = mul(Rx(angle), T(*unit(cross3(v1, v2))))
nodes["h_euler"] = turning(row(el, 0), row(wr, 0))
# pairBlend by channels: the shoulder's world translate and xyz angles to the elbow's, 0.25.
angles = lerp(euler_xyz(rot(sh)), euler_xyz(rot(el)), 0.25)
nodes["h_pair_euler"] = place(E(*angles), lerp(pos(sh), pos(el), 0.25))
# pairBlend by quaternion: 0.3 of the way from the elbow's world rotation to the wrist's along
# the shorter arc (the rotate order the Euler angles pass through changes nothing).
nodes["h_pair_quat"] = place(geodesic(rot(el), rot(wr), 0.3), lerp(pos(el), pos(wr), 0.3))

check(nodes)
print(f"{len(nodes)} utility and matrix node helpers match the independent computation")
