//===- MayaNodes.cpp - the utility node table and each node's semantics -----===//
//
// Each lowering writes its node's documented formula as an expression tree;
// the passes fold it with its neighbours like any expression. The formulas,
// defaults and sources are listed in docs/maya-nodes.md; a row here and a row
// there say the same thing.
//
//===----------------------------------------------------------------------===//
#include "frontend/MayaNodes.h"

#include "frontend/MayaConstraints.h"
#include "frontend/MayaCurves.h"
#include "frontend/MayaMatrixNodes.h"
#include "frontend/MayaScene.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace rigc::frontend {

namespace maya_expr {

namespace {
uint16_t depthOf(const ast::Expr &e) {
  uint16_t d = 0;
  for (const ast::ExprPtr &op : e.operands)
    d = std::max(d, op->depth);
  return static_cast<uint16_t>(d + 1);
}
} // namespace

ast::ExprPtr number(double v, SourceLoc loc) {
  auto n = std::make_unique<ast::Expr>(ast::Expr::Kind::Number, loc);
  n->number = v;
  return n;
}

ast::ExprPtr clone(const ast::Expr &e) {
  auto c = std::make_unique<ast::Expr>(e.kind, e.loc);
  c->unaryOp = e.unaryOp;
  c->binaryOp = e.binaryOp;
  c->isInt = e.isInt;
  c->depth = e.depth;
  c->index = e.index;
  c->number = e.number;
  c->name = e.name;
  c->opLoc = e.opLoc;
  c->length = e.length;
  for (const ast::ExprPtr &op : e.operands)
    c->operands.push_back(clone(*op));
  return c;
}

ast::ExprPtr binary(ast::BinaryOp op, ast::ExprPtr a, ast::ExprPtr b) {
  auto e = std::make_unique<ast::Expr>(ast::Expr::Kind::Binary, a->loc);
  e->binaryOp = op;
  e->opLoc = a->loc;
  e->operands.push_back(std::move(a));
  e->operands.push_back(std::move(b));
  e->depth = depthOf(*e);
  return e;
}

ast::ExprPtr call(std::string_view name, std::vector<ast::ExprPtr> args) {
  auto e = std::make_unique<ast::Expr>(ast::Expr::Kind::Call, args.front()->loc);
  e->name = std::string(name);
  e->length = static_cast<unsigned>(name.size());
  e->operands = std::move(args);
  e->depth = depthOf(*e);
  return e;
}

ast::ExprPtr ternary(ast::ExprPtr cond, ast::ExprPtr a, ast::ExprPtr b) {
  auto e = std::make_unique<ast::Expr>(ast::Expr::Kind::Ternary, cond->loc);
  e->opLoc = cond->loc;
  e->operands.push_back(std::move(cond));
  e->operands.push_back(std::move(a));
  e->operands.push_back(std::move(b));
  e->depth = depthOf(*e);
  return e;
}

bool constantEnum(MayaNodeInputs &in, const std::string &key, int last, int &value,
                  std::string &refusal) {
  const std::optional<double> v = in.constant(key);
  if (!v) {
    refusal = "its ." + key + " is connected; rigc compiles a constant " + key;
    return false;
  }
  if (*v != std::floor(*v) || *v < 0 || *v > last) {
    refusal = "its ." + key + " is " + std::to_string(*v) + ", not one of 0.." + std::to_string(last);
    return false;
  }
  value = static_cast<int>(*v);
  return true;
}

} // namespace maya_expr

namespace {

using namespace maya_expr;
using ast::BinaryOp;
using ast::ExprPtr;

ExprPtr add(ExprPtr a, ExprPtr b) { return binary(BinaryOp::Add, std::move(a), std::move(b)); }
ExprPtr sub(ExprPtr a, ExprPtr b) { return binary(BinaryOp::Sub, std::move(a), std::move(b)); }
ExprPtr mul(ExprPtr a, ExprPtr b) { return binary(BinaryOp::Mul, std::move(a), std::move(b)); }
ExprPtr div(ExprPtr a, ExprPtr b) { return binary(BinaryOp::Div, std::move(a), std::move(b)); }

/// The last character of an output's long name (`outputX` -> 'X'), which
/// names the matching input channel.
char channel(std::string_view output) { return output.back(); }

/// a * (1 - w) + b * w, the blend every blending node documents.
ExprPtr blend(ExprPtr a, ExprPtr b, MayaNodeInputs &in, const std::string &weight) {
  ExprPtr w = in.bind(in.value(weight));
  ExprPtr w2 = in.value(weight);
  return add(mul(std::move(a), sub(number(1, in.loc()), std::move(w))), mul(std::move(b), std::move(w2)));
}

//===----------------------------------------------------------------------===//
// The lowerings
//===----------------------------------------------------------------------===//

ExprPtr multiplyDivide(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  int op;
  if (!constantEnum(in, "operation", 3, op, refusal))
    return nullptr;
  const char c = channel(output);
  ExprPtr a = in.value(std::string("input1") + c);
  if (op == 0) // "Do nothing": input1
    return a;
  const std::string divisor = std::string("input2") + c;
  if (op == 2 && in.constant(divisor) == 0.0) {
    // The node page does not say what Maya outputs for x / 0: no value is made up.
    refusal = "it divides by ." + divisor + " = 0, and Maya's result for a division by zero is "
              "not documented";
    return nullptr;
  }
  ExprPtr b = in.value(divisor);
  if (op == 1)
    return mul(std::move(a), std::move(b));
  if (op == 2)
    return div(std::move(a), std::move(b));
  std::vector<ExprPtr> args;
  args.push_back(std::move(a));
  args.push_back(std::move(b));
  return call("pow", std::move(args));
}

ExprPtr plusMinusAverage(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  int op;
  if (!constantEnum(in, "operation", 3, op, refusal))
    return nullptr;
  // output1D reads input1D[k]; output2Dx reads input2D[k].input2Dx; ...
  std::string multi, child;
  if (output == "output1D") {
    multi = "input1D";
  } else {
    multi = output.substr(0, 8) == "output2D" ? "input2D" : "input3D";
    child = "." + multi + std::string(1, output.back());
  }
  const std::vector<unsigned> elements = in.indices(multi);
  if (elements.empty())
    return number(0, in.loc());
  auto element = [&](unsigned k) { return in.value(multi + "[" + std::to_string(k) + "]" + child); };
  ExprPtr acc = element(elements[0]);
  if (op == 0) // "No operation": the first element
    return acc;
  for (size_t k = 1; k < elements.size(); ++k)
    acc = op == 2 ? sub(std::move(acc), element(elements[k])) : add(std::move(acc), element(elements[k]));
  if (op == 3)
    acc = div(std::move(acc), number(static_cast<double>(elements.size()), in.loc()));
  return acc;
}

ExprPtr condition(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  int op;
  if (!constantEnum(in, "operation", 5, op, refusal))
    return nullptr;
  static constexpr BinaryOp kCompare[] = {BinaryOp::Eq, BinaryOp::Ne, BinaryOp::Gt,
                                          BinaryOp::Ge, BinaryOp::Lt, BinaryOp::Le};
  const char c = channel(output); // outColorR -> colorIfTrueR / colorIfFalseR
  ExprPtr test = binary(kCompare[op], in.value("firstTerm"), in.value("secondTerm"));
  return ternary(std::move(test), in.value(std::string("colorIfTrue") + c),
                 in.value(std::string("colorIfFalse") + c));
}

ExprPtr clampNode(MayaNodeInputs &in, std::string_view output, std::string &) {
  const char c = channel(output);
  std::vector<ExprPtr> args;
  args.push_back(in.value(std::string("min") + c));
  args.push_back(in.value(std::string("max") + c));
  args.push_back(in.value(std::string("input") + c));
  return call("clamp", std::move(args)); // value<min ? min : value>max ? max : value
}

ExprPtr setRange(MayaNodeInputs &in, std::string_view output, std::string &) {
  const char c = channel(output);
  const std::string x(1, c);
  ExprPtr oldMin = in.bind(in.value("oldMin" + x));
  ExprPtr oldMax = in.bind(in.value("oldMax" + x));
  auto copy = [](const ExprPtr &local) { return clone(*local); };
  ExprPtr newMin = in.bind(in.value("min" + x));
  std::vector<ExprPtr> args;
  args.push_back(copy(oldMin));
  args.push_back(copy(oldMax));
  args.push_back(in.value("value" + x));
  ExprPtr t = div(sub(call("clamp", std::move(args)), copy(oldMin)), sub(copy(oldMax), copy(oldMin)));
  return add(copy(newMin), mul(std::move(t), sub(in.value("max" + x), copy(newMin))));
}

ExprPtr reverse(MayaNodeInputs &in, std::string_view output, std::string &) {
  return sub(number(1, in.loc()), in.value(std::string("input") + channel(output)));
}

ExprPtr blendColors(MayaNodeInputs &in, std::string_view output, std::string &) {
  const char c = channel(output);
  // color1 * blender + color2 * (1 - blender)
  return blend(in.value(std::string("color2") + c), in.value(std::string("color1") + c), in, "blender");
}

ExprPtr blendTwoAttr(MayaNodeInputs &in, std::string_view, std::string &) {
  return blend(in.value("input[0]"), in.value("input[1]"), in, "attributesBlender");
}

ExprPtr addDoubleLinear(MayaNodeInputs &in, std::string_view, std::string &) {
  return add(in.value("input1"), in.value("input2"));
}

ExprPtr multDoubleLinear(MayaNodeInputs &in, std::string_view, std::string &) {
  return mul(in.value("input1"), in.value("input2"));
}

ExprPtr choice(MayaNodeInputs &in, std::string_view, std::string &refusal) {
  const std::optional<double> s = in.constant("selector");
  if (!s) {
    refusal = "its .selector is connected; rigc compiles a constant selector";
    return nullptr;
  }
  const std::vector<unsigned> elements = in.indices("input");
  const double k = std::floor(*s);
  if (k < 0 || std::find(elements.begin(), elements.end(), static_cast<unsigned>(k)) == elements.end()) {
    refusal = "its .selector " + std::to_string(static_cast<long long>(k)) + " selects no input";
    return nullptr;
  }
  return in.value("input[" + std::to_string(static_cast<unsigned>(k)) + "]");
}

ExprPtr blendWeighted(MayaNodeInputs &in, std::string_view, std::string &) {
  ExprPtr acc;
  for (unsigned k : in.indices("input")) {
    const std::string i = "[" + std::to_string(k) + "]";
    ExprPtr term = mul(in.value("input" + i), in.value("weight" + i));
    acc = acc ? add(std::move(acc), std::move(term)) : std::move(term);
  }
  return acc ? std::move(acc) : number(0, in.loc());
}

ExprPtr animBlendAdditive(MayaNodeInputs &in, std::string_view, std::string &) {
  return add(mul(in.value("inputA"), in.value("weightA")), mul(in.value("inputB"), in.value("weightB")));
}

ExprPtr animBlendAdditiveRotation(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  int mode;
  if (!constantEnum(in, "accumulationMode", 1, mode, refusal))
    return nullptr;
  if (mode != 0) {
    refusal = "it accumulates rotations by layer (.accumulationMode 1), which combines whole "
              "rotations, not one channel at a time";
    return nullptr;
  }
  // By component: outputX = inputAX * weightA + inputBX * weightB.
  const char c = channel(output);
  return add(mul(in.value(std::string("inputA") + c), in.value("weightA")),
             mul(in.value(std::string("inputB") + c), in.value("weightB")));
}

ExprPtr pairBlend(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  const char c = channel(output);
  const bool rotate = output.substr(0, 9) == "outRotate";
  int interpolation = 0;
  if (rotate && !constantEnum(in, "rotInterpolation", 1, interpolation, refusal))
    return nullptr;
  // translateXMode .. / rotateMode: 0 blends the inputs, 1 is input 1 only, 2 input 2 only.
  int mode;
  if (!constantEnum(in, rotate ? "rotateMode" : std::string("translate") + c + "Mode", 2, mode, refusal))
    return nullptr;
  const std::string base = rotate ? "inRotate" : "inTranslate";
  if (mode != 0)
    return in.value(base + c + (mode == 1 ? "1" : "2"));
  if (interpolation == 1) // whole rotations as quaternions
    return matrix_nodes::quaternionPairBlend(in, output, refusal);
  return blend(in.value(base + c + "1"), in.value(base + c + "2"), in, "weight");
}

struct RampEntry {
  double position, value;
  int interp;
};

/// A Spline ramp segment from entry k to k + 1 at x = t - position(k): the
/// cubic Hermite whose slopes at its ends are the slopes between the
/// neighbouring entries, (v[k+1] - v[k-1]) / (p[k+1] - p[k-1]) and
/// (v[k+2] - v[k]) / (p[k+2] - p[k]), a missing neighbour standing one
/// segment beyond with its end's value (a Catmull-Rom spline over uneven
/// positions). Autodesk's own Maya-to-Arnold ramp (MtoA, shaders/src/
/// MayaUtils.cpp, IT_SPLINE) evaluates Maya's ramps so; the coefficients are
/// computed here in double, the segment is ((c3 x + c2) x + m0) x + v[k].
ExprPtr splineSegment(MayaNodeInputs &in, const std::vector<RampEntry> &e, size_t k, ExprPtr x) {
  const RampEntry &a = e[k], &b = e[k + 1];
  const double dp = b.position - a.position, dv = b.value - a.value;
  const double p0 = k > 0 ? e[k - 1].position : a.position - dp;
  const double v0 = k > 0 ? e[k - 1].value : a.value;
  const double p3 = k + 2 < e.size() ? e[k + 2].position : b.position + dp;
  const double v3 = k + 2 < e.size() ? e[k + 2].value : b.value;
  const double m0 = (b.value - v0) / (b.position - p0), m1 = (v3 - a.value) / (p3 - a.position);
  const double d0 = dp * m0, d1 = dp * m1;
  const double c3 = (d0 + d1 - 2 * dv) / (dp * dp * dp), c2 = (3 * dv - 2 * d0 - d1) / (dp * dp);
  const SourceLoc loc = in.loc();
  ExprPtr xs = in.bind(std::move(x));
  ExprPtr cubic = add(mul(number(c3, loc), clone(*xs)), number(c2, loc));
  cubic = add(mul(std::move(cubic), clone(*xs)), number(m0, loc));
  return add(mul(std::move(cubic), std::move(xs)), number(a.value, loc));
}

/// The value ramp at `t` (a local): constant outside the first and last
/// positions, each segment interpolated as its left entry says.
ExprPtr valueRamp(MayaNodeInputs &in, const ExprPtr &t, std::string &refusal) {
  using Entry = RampEntry;
  std::vector<Entry> entries;
  for (unsigned k : in.indices("value")) {
    const std::string e = "value[" + std::to_string(k) + "].";
    auto p = in.constant(e + "value_Position"), v = in.constant(e + "value_FloatValue"),
         i = in.constant(e + "value_Interp");
    if (!p || !v || !i) {
      refusal = "its ramp entry value[" + std::to_string(k) + "] is connected; rigc compiles a constant ramp";
      return nullptr;
    }
    if (*i != 0 && *i != 1 && *i != 2 && *i != 3) {
      refusal = "its ramp entry value[" + std::to_string(k) + "] has interpolation " +
                std::to_string(static_cast<long long>(*i)) + ", not 0..3 (None, Linear, Smooth, Spline)";
      return nullptr;
    }
    entries.push_back({*p, *v, static_cast<int>(*i)});
  }
  if (entries.empty()) {
    refusal = "its value ramp has no entry";
    return nullptr;
  }
  // The file keeps entries in creation order; the ramp is by position.
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry &a, const Entry &b) { return a.position < b.position; });
  auto tRef = [&] { return clone(*t); };
  const SourceLoc loc = in.loc();
  ExprPtr result = number(entries.back().value, loc); // at and beyond the last position
  for (size_t k = entries.size() - 1; k-- > 0;) {
    const Entry &a = entries[k], &b = entries[k + 1];
    ExprPtr segment;
    if (a.interp == 0 || b.position == a.position) { // None: the left value
      segment = number(a.value, loc);
    } else if (a.interp == 3) {
      segment = splineSegment(in, entries, k, sub(tRef(), number(a.position, loc)));
    } else {
      ExprPtr u = div(sub(tRef(), number(a.position, loc)), number(b.position - a.position, loc));
      if (a.interp == 2) { // Smooth: u*u*(3 - 2u)
        ExprPtr uu = in.bind(std::move(u));
        ExprPtr u2 = clone(*uu);
        ExprPtr u3 = clone(*uu);
        u = mul(mul(std::move(uu), std::move(u2)),
                sub(number(3, loc), mul(number(2, loc), std::move(u3))));
      }
      segment = add(number(a.value, loc), mul(std::move(u), number(b.value - a.value, loc)));
    }
    result = ternary(binary(BinaryOp::Lt, tRef(), number(b.position, loc)), std::move(segment),
                     std::move(result));
  }
  return ternary(binary(BinaryOp::Lt, tRef(), number(entries.front().position, loc)),
                 number(entries.front().value, loc), std::move(result));
}

ExprPtr remapValue(MayaNodeInputs &in, std::string_view output, std::string &refusal) {
  if (output != "outValue") {
    refusal = "its color ramp (." + std::string(output) + ") is not compiled; rigc compiles the value ramp";
    return nullptr;
  }
  // t = (inputValue - inputMin) / (inputMax - inputMin)
  ExprPtr inMin = in.bind(in.value("inputMin"));
  ExprPtr t = in.bind(div(sub(in.value("inputValue"), clone(*inMin)),
                          sub(in.value("inputMax"), clone(*inMin))));
  ExprPtr ramp = valueRamp(in, t, refusal);
  if (!ramp)
    return nullptr;
  // outValue = outputMin + ramp(t) * (outputMax - outputMin)
  ExprPtr outMin = in.bind(in.value("outputMin"));
  return add(clone(*outMin),
             mul(std::move(ramp), sub(in.value("outputMax"), clone(*outMin))));
}

/// A set driven key (animCurveU*: the input is the driver's value) or a time
/// curve (animCurveT*: the scene time in its time unit, unless .input is
/// connected): frontend/MayaCurves.h reads the keys in rigc's units, and the
/// curve operation evaluates the table ir::resolveCurve makes of them. An
/// angle curve's keys are degrees; the network's values are Maya's internal
/// radians, so its output is scaled by pi/180 (the boundary's 180/pi undoes
/// it where the curve drives a rotation; -O2 folds the pair).
ExprPtr animCurve(MayaNodeInputs &in, std::string_view, std::string &refusal) {
  ir::AnimCurve curve;
  if (!readAnimCurve(in.scene(), in.node(), in.diag(), curve)) {
    refusal = "its keys cannot be read (the error above)";
    return nullptr;
  }
  const std::string &type = in.scene().nodes[in.node()].type;
  ExprPtr x = in.value("input");
  if (isTimeCurveType(type) && in.constant("input")) {
    const std::optional<double> perSecond = timeUnitsPerSecond(in.scene().units.time);
    if (!perSecond) {
      refusal = "the scene's time unit '" + in.scene().units.time + "' is not one rigc knows";
      return nullptr;
    }
    x = mul(in.sceneTime(), number(*perSecond, in.loc()));
  }
  auto e = std::make_unique<ast::Expr>(ast::Expr::Kind::Curve, in.loc());
  e->index = in.addTable(ir::resolveCurve(curve));
  e->depth = static_cast<uint16_t>(std::min<unsigned>(x->depth + 1u, 0xffffu));
  e->operands.push_back(std::move(x));
  const bool angle = type == "animCurveUA" || type == "animCurveTA";
  return angle ? mul(std::move(e), number(M_PI / 180, in.loc())) : ExprPtr(std::move(e));
}

//===----------------------------------------------------------------------===//
// The table
//===----------------------------------------------------------------------===//

#define XYZ(s, l, d)                                                                               \
  {s, l, 0, {l "X", l "Y", l "Z"}}, {s "x", l "X", d}, {s "y", l "Y", d}, {s "z", l "Z", d}
#define XYZ_UNIT(s, l, u)                                                                          \
  {s, l, 0, {l "X", l "Y", l "Z"}, u}, {s "x", l "X", 0, {}, u}, {s "y", l "Y", 0, {}, u},          \
      {s "z", l "Z", 0, {}, u}
#define RGB(s, l, d)                                                                               \
  {s, l, 0, {l "R", l "G", l "B"}}, {s "r", l "R", d}, {s "g", l "G", d}, {s "b", l "B", d}

constexpr MayaNodeAttr kMultiplyDivide[] = {
    XYZ("i1", "input1", 0), XYZ("i2", "input2", 0), {"op", "operation", 1}, XYZ("o", "output", 0)};
constexpr std::string_view kXyzOut[] = {"outputX", "outputY", "outputZ"};

constexpr MayaNodeAttr kPlusMinusAverage[] = {
    {"op", "operation", 1},
    {"i1", "input1D", 0},
    {"i2", "input2D", 0, {"input2Dx", "input2Dy"}},
    {"i2x", "input2Dx", 0},
    {"i2y", "input2Dy", 0},
    {"i3", "input3D", 0, {"input3Dx", "input3Dy", "input3Dz"}},
    {"i3x", "input3Dx", 0},
    {"i3y", "input3Dy", 0},
    {"i3z", "input3Dz", 0},
    {"o1", "output1D", 0},
    {"o2", "output2D", 0, {"output2Dx", "output2Dy"}},
    {"o2x", "output2Dx", 0},
    {"o2y", "output2Dy", 0},
    {"o3", "output3D", 0, {"output3Dx", "output3Dy", "output3Dz"}},
    {"o3x", "output3Dx", 0},
    {"o3y", "output3Dy", 0},
    {"o3z", "output3Dz", 0}};
constexpr std::string_view kPlusMinusAverageOut[] = {"output1D",  "output2Dx", "output2Dy",
                                                      "output3Dx", "output3Dy", "output3Dz"};

constexpr MayaNodeAttr kCondition[] = {
    {"op", "operation", 0}, {"ft", "firstTerm", 0}, {"st", "secondTerm", 0},
    RGB("ct", "colorIfTrue", 0), RGB("cf", "colorIfFalse", 1), RGB("oc", "outColor", 0)};
constexpr std::string_view kOutColor[] = {"outColorR", "outColorG", "outColorB"};

constexpr MayaNodeAttr kClamp[] = {RGB("mn", "min", 0), RGB("mx", "max", 0), RGB("ip", "input", 0),
                                   RGB("op", "output", 0)};
constexpr std::string_view kRgbOut[] = {"outputR", "outputG", "outputB"};

constexpr MayaNodeAttr kSetRange[] = {
    {"v", "value", 0, {"valueX", "valueY", "valueZ"}},
    {"vx", "valueX", 0}, {"vy", "valueY", 0}, {"vz", "valueZ", 0},
    {"n", "min", 0, {"minX", "minY", "minZ"}},
    {"nx", "minX", 0}, {"ny", "minY", 0}, {"nz", "minZ", 0},
    {"m", "max", 0, {"maxX", "maxY", "maxZ"}},
    {"mx", "maxX", 0}, {"my", "maxY", 0}, {"mz", "maxZ", 0},
    {"on", "oldMin", 0, {"oldMinX", "oldMinY", "oldMinZ"}},
    {"onx", "oldMinX", 0}, {"ony", "oldMinY", 0}, {"onz", "oldMinZ", 0},
    {"om", "oldMax", 0, {"oldMaxX", "oldMaxY", "oldMaxZ"}},
    {"omx", "oldMaxX", 0}, {"omy", "oldMaxY", 0}, {"omz", "oldMaxZ", 0},
    {"o", "outValue", 0, {"outValueX", "outValueY", "outValueZ"}},
    {"ox", "outValueX", 0}, {"oy", "outValueY", 0}, {"oz", "outValueZ", 0}};
constexpr std::string_view kOutValueXyz[] = {"outValueX", "outValueY", "outValueZ"};

constexpr MayaNodeAttr kReverse[] = {XYZ("i", "input", 0), XYZ("o", "output", 0)};

// color1 defaults to red (1, 0, 0) and color2 to blue (0, 0, 1).
constexpr MayaNodeAttr kBlendColors[] = {
    {"c1", "color1", 0, {"color1R", "color1G", "color1B"}},
    {"c1r", "color1R", 1}, {"c1g", "color1G", 0}, {"c1b", "color1B", 0},
    {"c2", "color2", 0, {"color2R", "color2G", "color2B"}},
    {"c2r", "color2R", 0}, {"c2g", "color2G", 0}, {"c2b", "color2B", 1},
    {"b", "blender", 0.5}, RGB("op", "output", 0)};

constexpr MayaNodeAttr kBlendTwoAttr[] = {
    {"i", "input", 0}, {"ab", "attributesBlender", 0}, {"o", "output", 0}};
constexpr std::string_view kOutput[] = {"output"};

constexpr auto kCm = PlugUnit::Distance;
constexpr auto kRad = PlugUnit::Angle;
// "distance (double)" on the node page: setAttr values in the scene's linear unit.
constexpr MayaNodeAttr kDoubleLinear[] = {
    {"i1", "input1", 0, {}, kCm}, {"i2", "input2", 0, {}, kCm}, {"o", "output", 0, {}, kCm}};

constexpr MayaNodeAttr kChoice[] = {{"s", "selector", 0}, {"i", "input", 0}, {"o", "output", 0}};

constexpr MayaNodeAttr kBlendWeighted[] = {
    {"i", "input", 0}, {"w", "weight", 1}, {"o", "output", 0}};

constexpr MayaNodeAttr kAnimBlendAdditive[] = {{"ia", "inputA", 0}, {"ib", "inputB", 0},
                                               {"wa", "weightA", 1}, {"wb", "weightB", 1},
                                               {"o", "output", 0}};
constexpr MayaNodeAttr kAnimBlendAdditiveDA[] = {{"ia", "inputA", 0, {}, kRad}, {"ib", "inputB", 0, {}, kRad},
                                                 {"wa", "weightA", 1}, {"wb", "weightB", 1},
                                                 {"o", "output", 0, {}, kRad}};
constexpr MayaNodeAttr kAnimBlendAdditiveDL[] = {{"ia", "inputA", 0, {}, kCm}, {"ib", "inputB", 0, {}, kCm},
                                                 {"wa", "weightA", 1}, {"wb", "weightB", 1},
                                                 {"o", "output", 0, {}, kCm}};

constexpr MayaNodeAttr kAnimBlendAdditiveRotation[] = {
    XYZ_UNIT("ia", "inputA", kRad), XYZ_UNIT("ib", "inputB", kRad), {"wa", "weightA", 1},
    {"wb", "weightB", 1}, {"acm", "accumulationMode", 0}, XYZ_UNIT("o", "output", kRad)};

constexpr MayaNodeAttr kPairBlend[] = {
    {"it1", "inTranslate1", 0, {"inTranslateX1", "inTranslateY1", "inTranslateZ1"}, kCm},
    {"itx1", "inTranslateX1", 0, {}, kCm}, {"ity1", "inTranslateY1", 0, {}, kCm},
    {"itz1", "inTranslateZ1", 0, {}, kCm},
    {"it2", "inTranslate2", 0, {"inTranslateX2", "inTranslateY2", "inTranslateZ2"}, kCm},
    {"itx2", "inTranslateX2", 0, {}, kCm}, {"ity2", "inTranslateY2", 0, {}, kCm},
    {"itz2", "inTranslateZ2", 0, {}, kCm},
    {"ir1", "inRotate1", 0, {"inRotateX1", "inRotateY1", "inRotateZ1"}, kRad},
    {"irx1", "inRotateX1", 0, {}, kRad}, {"iry1", "inRotateY1", 0, {}, kRad},
    {"irz1", "inRotateZ1", 0, {}, kRad},
    {"ir2", "inRotate2", 0, {"inRotateX2", "inRotateY2", "inRotateZ2"}, kRad},
    {"irx2", "inRotateX2", 0, {}, kRad}, {"iry2", "inRotateY2", 0, {}, kRad},
    {"irz2", "inRotateZ2", 0, {}, kRad},
    {"w", "weight", 1}, {"ri", "rotInterpolation", 0}, {"rm", "rotateMode", 0}, {"ro", "rotateOrder", 0},
    {"txm", "translateXMode", 0}, {"tym", "translateYMode", 0}, {"tzm", "translateZMode", 0},
    {"ot", "outTranslate", 0, {"outTranslateX", "outTranslateY", "outTranslateZ"}, kCm},
    {"otx", "outTranslateX", 0, {}, kCm}, {"oty", "outTranslateY", 0, {}, kCm},
    {"otz", "outTranslateZ", 0, {}, kCm},
    {"or", "outRotate", 0, {"outRotateX", "outRotateY", "outRotateZ"}, kRad},
    {"orx", "outRotateX", 0, {}, kRad}, {"ory", "outRotateY", 0, {}, kRad},
    {"orz", "outRotateZ", 0, {}, kRad}};
constexpr std::string_view kPairBlendOut[] = {"outTranslateX", "outTranslateY", "outTranslateZ",
                                              "outRotateX",    "outRotateY",    "outRotateZ"};

constexpr MayaNodeAttr kRemapValue[] = {
    {"i", "inputValue", 0}, {"imn", "inputMin", 0}, {"imx", "inputMax", 1},
    {"omn", "outputMin", 0}, {"omx", "outputMax", 1},
    {"vl", "value", 0, {"value_Position", "value_FloatValue", "value_Interp"}},
    {"vp", "value_Position", 0}, {"fv", "value_FloatValue", 0}, {"vi", "value_Interp", 0},
    {"ov", "outValue", 0}, RGB("oc", "outColor", 0)};
constexpr std::string_view kRemapValueOut[] = {"outValue", "outColorR", "outColorG", "outColorB"};

constexpr MayaNodeAttr kAnimCurve[] = {{"i", "input", 0}, {"o", "output", 0}};

// Issue 19's matrix and vector nodes (docs/maya-nodes.md gives each name's
// source; a name no source gives is listed by its long name only).
#define MATRIX(s, l) {s, l, 0, {}, PlugUnit::Unitless, true}
#define MATRIX_OUT(l)                                                                              \
  l ".m00", l ".m01", l ".m02", l ".m03", l ".m10", l ".m11", l ".m12", l ".m13", l ".m20",       \
      l ".m21", l ".m22", l ".m23", l ".m30", l ".m31", l ".m32", l ".m33"
#define XYZ_LONG(l, d)                                                                             \
  {l, l, 0, {l "X", l "Y", l "Z"}}, {l "X", l "X", d}, {l "Y", l "Y", d}, {l "Z", l "Z", d}

constexpr MayaNodeAttr kDecomposeMatrix[] = {
    MATRIX("imat", "inputMatrix"), {"ro", "inputRotateOrder", 0},
    XYZ_UNIT("ot", "outputTranslate", kCm), XYZ_UNIT("or", "outputRotate", kRad),
    XYZ("os", "outputScale", 0), XYZ("osh", "outputShear", 0),
    {"oq", "outputQuat", 0, {"outputQuatX", "outputQuatY", "outputQuatZ", "outputQuatW"}},
    {"oqx", "outputQuatX", 0}, {"oqy", "outputQuatY", 0}, {"oqz", "outputQuatZ", 0}, {"oqw", "outputQuatW", 0}};
constexpr std::string_view kDecomposeMatrixOut[] = {
    "outputTranslateX", "outputTranslateY", "outputTranslateZ", "outputRotateX", "outputRotateY",
    "outputRotateZ",    "outputScaleX",     "outputScaleY",     "outputScaleZ",  "outputShearX",
    "outputShearY",     "outputShearZ",     "outputQuatX",      "outputQuatY",   "outputQuatZ",
    "outputQuatW"};

// inputScale's default 1 and useEulerRotation's default on are inferred
// (docs/maya-nodes.md, composeMatrix); inputQuatW's 1 is the page's.
constexpr MayaNodeAttr kComposeMatrix[] = {
    XYZ_UNIT("it", "inputTranslate", kCm), XYZ_UNIT("ir", "inputRotate", kRad), XYZ("is", "inputScale", 1),
    XYZ_LONG("inputShear", 0),
    {"iq", "inputQuat", 0, {"inputQuatX", "inputQuatY", "inputQuatZ", "inputQuatW"}},
    {"inputQuatX", "inputQuatX", 0}, {"inputQuatY", "inputQuatY", 0}, {"inputQuatZ", "inputQuatZ", 0},
    {"iqw", "inputQuatW", 1}, {"inputRotateOrder", "inputRotateOrder", 0},
    {"useEulerRotation", "useEulerRotation", 1}, MATRIX("omat", "outputMatrix")};
constexpr std::string_view kOutputMatrixOut[] = {MATRIX_OUT("outputMatrix")};

constexpr MayaNodeAttr kMultMatrix[] = {MATRIX("i", "matrixIn"), MATRIX("o", "matrixSum")};
constexpr std::string_view kMatrixSumOut[] = {MATRIX_OUT("matrixSum")};

constexpr MayaNodeAttr kMatrixToMatrix[] = {MATRIX("imat", "inputMatrix"), MATRIX("omat", "outputMatrix")};

#define IN_ROW(r, d0, d1, d2, d3)                                                                  \
  {"in" #r "0", "in" #r "0", d0}, {"in" #r "1", "in" #r "1", d1}, {"in" #r "2", "in" #r "2", d2},     \
      {"in" #r "3", "in" #r "3", d3}
constexpr MayaNodeAttr kFourByFourMatrix[] = {IN_ROW(0, 1, 0, 0, 0), IN_ROW(1, 0, 1, 0, 0),
                                              IN_ROW(2, 0, 0, 1, 0), IN_ROW(3, 0, 0, 0, 1),
                                              MATRIX("output", "output")};
#undef IN_ROW
constexpr std::string_view kFourByFourOut[] = {MATRIX_OUT("output")};

constexpr MayaNodeAttr kPointMatrixMult[] = {MATRIX("im", "inMatrix"), XYZ_UNIT("ip", "inPoint", kCm),
                                             {"vm", "vectorMultiply", 0}, XYZ_UNIT("o", "output", kCm)};

constexpr MayaNodeAttr kVectorProduct[] = {XYZ("i1", "input1", 0), XYZ("i2", "input2", 0),
                                           MATRIX("m", "matrix"), {"no", "normalizeOutput", 0},
                                           {"op", "operation", 1}, XYZ("o", "output", 0)};

constexpr MayaNodeAttr kDistanceBetween[] = {XYZ("p1", "point1", 0), XYZ("p2", "point2", 0),
                                             MATRIX("im1", "inMatrix1"), MATRIX("im2", "inMatrix2"),
                                             {"d", "distance", 0}};
constexpr std::string_view kDistanceOut[] = {"distance"};

constexpr MayaNodeAttr kAngleBetween[] = {XYZ("v1", "vector1", 0), XYZ("v2", "vector2", 0),
                                          XYZ("ax", "axis", 0), {"a", "angle", 0, {}, kRad},
                                          XYZ_UNIT("eu", "euler", kRad)};
constexpr std::string_view kAngleBetweenOut[] = {"angle", "axisX", "axisY", "axisZ",
                                                 "eulerX", "eulerY", "eulerZ"};

// The short names as scenes write them; floatMath's operation is `_cnd`.
constexpr MayaNodeAttr kFloatMath[] = {
    {"_fa", "floatA", 0}, {"_fb", "floatB", 0}, {"_cnd", "operation", 0}, {"of", "outFloat", 0}};
constexpr MayaNodeAttr kFloatCondition[] = {
    {"_fa", "floatA", 0}, {"_fb", "floatB", 0}, {"_cnd", "condition", 0}, {"of", "outFloat", 0}};
constexpr std::string_view kOutFloat[] = {"outFloat"};

// Constraints (issue 19; frontend/MayaConstraints.h). The short names are
// the ones Maya writes in .ma files (docs/maya-nodes.md, "Constraints"); each
// target is an element of the multi `target` (`.tg[1].tpm`), its weight
// `targetWeight` connected from the node's own `wN` alias.
#define TARGET_PLACE                                                                               \
  {"tg", "target", 0}, MATRIX("tpm", "targetParentMatrix"), {"tw", "targetWeight", 1},              \
      XYZ_UNIT("tt", "targetTranslate", kCm), XYZ_UNIT("trp", "targetRotatePivot", kCm),              \
      XYZ_UNIT("trt", "targetRotateTranslate", kCm)
#define TARGET_ROTATION                                                                            \
  XYZ_UNIT("tr", "targetRotate", kRad), {"tro", "targetRotateOrder", 0},                           \
      XYZ_UNIT("tjo", "targetJointOrient", kRad)
#define CONSTRAINED_PLACE                                                                          \
  MATRIX("cpim", "constraintParentInverseMatrix"), XYZ_UNIT("crp", "constraintRotatePivot", kCm),   \
      XYZ_UNIT("crt", "constraintRotateTranslate", kCm)
#define CONSTRAINED_ROTATION                                                                       \
  {"cro", "constraintRotateOrder", 0}, XYZ_UNIT("cjo", "constraintJointOrient", kRad),              \
      {"int", "interpType", 1}
// The rest position (docs/maya-nodes.md, "Rest position"): enableRestPosition's
// default off is inferred (Maya's command writes `.erp yes` on every constraint it
// makes); restScale's short name is not found, and its default 1 is inferred.
#define REST_ENABLE {"erp", "enableRestPosition", 0}
#define REST_TRANSLATE XYZ_UNIT("rst", "restTranslate", kCm)
#define REST_ROTATE XYZ_UNIT("rsrr", "restRotate", kRad)

constexpr MayaNodeAttr kPointConstraint[] = {
    TARGET_PLACE, CONSTRAINED_PLACE, XYZ_UNIT("o", "offset", kCm),
    {"constraintOffsetPolarity", "constraintOffsetPolarity", 1},
    XYZ_UNIT("ct", "constraintTranslate", kCm), REST_ENABLE, REST_TRANSLATE};
constexpr std::string_view kConstraintTranslateOut[] = {"constraintTranslateX", "constraintTranslateY",
                                                        "constraintTranslateZ"};

constexpr MayaNodeAttr kOrientConstraint[] = {
    {"tg", "target", 0}, MATRIX("tpm", "targetParentMatrix"), {"tw", "targetWeight", 1}, TARGET_ROTATION,
    MATRIX("cpim", "constraintParentInverseMatrix"), CONSTRAINED_ROTATION, XYZ_UNIT("o", "offset", kRad),
    XYZ_UNIT("cr", "constraintRotate", kRad), REST_ENABLE, REST_ROTATE};
constexpr std::string_view kConstraintRotateOut[] = {"constraintRotateX", "constraintRotateY",
                                                     "constraintRotateZ"};

constexpr MayaNodeAttr kParentConstraint[] = {
    TARGET_PLACE, TARGET_ROTATION, XYZ_UNIT("tot", "targetOffsetTranslate", kCm),
    XYZ_UNIT("tor", "targetOffsetRotate", kRad), XYZ("ts", "targetScale", 1), CONSTRAINED_PLACE,
    CONSTRAINED_ROTATION, XYZ_UNIT("ct", "constraintTranslate", kCm), XYZ_UNIT("cr", "constraintRotate", kRad),
    REST_ENABLE, REST_TRANSLATE, REST_ROTATE};
constexpr std::string_view kParentConstraintOut[] = {
    "constraintTranslateX", "constraintTranslateY", "constraintTranslateZ",
    "constraintRotateX",    "constraintRotateY",    "constraintRotateZ"};

constexpr MayaNodeAttr kScaleConstraint[] = {
    {"tg", "target", 0}, MATRIX("tpm", "targetParentMatrix"), {"tw", "targetWeight", 1},
    XYZ("ts", "targetScale", 1), MATRIX("cpim", "constraintParentInverseMatrix"), XYZ("o", "offset", 1),
    XYZ("cs", "constraintScale", 0), REST_ENABLE, XYZ_LONG("restScale", 1)};
constexpr std::string_view kConstraintScaleOut[] = {"constraintScaleX", "constraintScaleY", "constraintScaleZ"};

// aimVector's (1, 0, 0), upVector's and worldUpVector's (0, 1, 0) defaults are the
// aimConstraint command's; worldUpType's is not documented (an unset one is refused).
constexpr MayaNodeAttr kAimConstraint[] = {
    TARGET_PLACE, CONSTRAINED_PLACE, {"cro", "constraintRotateOrder", 0},
    XYZ_UNIT("cjo", "constraintJointOrient", kRad), XYZ_UNIT("ct", "constraintTranslate", kCm),
    XYZ_UNIT("o", "offset", kRad), {"a", "aimVector", 0, {"aimVectorX", "aimVectorY", "aimVectorZ"}},
    {"ax", "aimVectorX", 1}, {"ay", "aimVectorY", 0}, {"az", "aimVectorZ", 0},
    {"u", "upVector", 0, {"upVectorX", "upVectorY", "upVectorZ"}},
    {"ux", "upVectorX", 0}, {"uy", "upVectorY", 1}, {"uz", "upVectorZ", 0},
    {"wu", "worldUpVector", 0, {"worldUpVectorX", "worldUpVectorY", "worldUpVectorZ"}},
    {"wux", "worldUpVectorX", 0}, {"wuy", "worldUpVectorY", 1}, {"wuz", "worldUpVectorZ", 0},
    {"wut", "worldUpType", 0}, MATRIX("wum", "worldUpMatrix"), XYZ_UNIT("cr", "constraintRotate", kRad),
    REST_ENABLE, REST_ROTATE};

#undef TARGET_PLACE
#undef TARGET_ROTATION
#undef CONSTRAINED_PLACE
#undef CONSTRAINED_ROTATION
#undef REST_ENABLE
#undef REST_TRANSLATE
#undef REST_ROTATE

#undef MATRIX
#undef MATRIX_OUT
#undef XYZ_LONG

#undef XYZ
#undef XYZ_UNIT
#undef RGB

#define NODE_REFERENCE(type) "https://help.autodesk.com/cloudhelp/2022/ENU/Maya-Tech-Docs/Nodes/" type ".html"

const MayaNodeType kNodeTypes[] = {
    {"multiplyDivide", kMultiplyDivide, kXyzOut, multiplyDivide, NODE_REFERENCE("multiplyDivide")},
    {"plusMinusAverage", kPlusMinusAverage, kPlusMinusAverageOut, plusMinusAverage,
     NODE_REFERENCE("plusMinusAverage")},
    {"condition", kCondition, kOutColor, condition, NODE_REFERENCE("condition")},
    {"clamp", kClamp, kRgbOut, clampNode, NODE_REFERENCE("clamp")},
    {"setRange", kSetRange, kOutValueXyz, setRange, NODE_REFERENCE("setRange")},
    {"reverse", kReverse, kXyzOut, reverse, NODE_REFERENCE("reverse")},
    {"blendColors", kBlendColors, kRgbOut, blendColors, NODE_REFERENCE("blendColors")},
    {"blendTwoAttr", kBlendTwoAttr, kOutput, blendTwoAttr, NODE_REFERENCE("blendTwoAttr")},
    {"addDoubleLinear", kDoubleLinear, kOutput, addDoubleLinear, NODE_REFERENCE("addDoubleLinear")},
    {"multDoubleLinear", kDoubleLinear, kOutput, multDoubleLinear, NODE_REFERENCE("multDoubleLinear")},
    {"remapValue", kRemapValue, kRemapValueOut, remapValue, NODE_REFERENCE("remapValue")},
    {"choice", kChoice, kOutput, choice, NODE_REFERENCE("choice")},
    {"blendWeighted", kBlendWeighted, kOutput, blendWeighted, NODE_REFERENCE("blendWeighted")},
    {"animBlendNodeAdditive", kAnimBlendAdditive, kOutput, animBlendAdditive,
     NODE_REFERENCE("animBlendNodeAdditive")},
    {"animBlendNodeAdditiveDA", kAnimBlendAdditiveDA, kOutput, animBlendAdditive,
     NODE_REFERENCE("animBlendNodeAdditiveDA")},
    {"animBlendNodeAdditiveDL", kAnimBlendAdditiveDL, kOutput, animBlendAdditive,
     NODE_REFERENCE("animBlendNodeAdditiveDL")},
    {"animBlendNodeAdditiveRotation", kAnimBlendAdditiveRotation, kXyzOut, animBlendAdditiveRotation,
     NODE_REFERENCE("animBlendNodeAdditiveRotation")},
    {"pairBlend", kPairBlend, kPairBlendOut, pairBlend, NODE_REFERENCE("pairBlend")},
    // The animation curves (set driven keys and time curves), every kind.
    {"animCurveUA", kAnimCurve, kOutput, animCurve, NODE_REFERENCE("animCurveUA")},
    {"animCurveUL", kAnimCurve, kOutput, animCurve, NODE_REFERENCE("animCurveUL")},
    {"animCurveUU", kAnimCurve, kOutput, animCurve, NODE_REFERENCE("animCurveUU")},
    {"animCurveUT", kAnimCurve, kOutput, animCurve, NODE_REFERENCE("animCurveUT")},
    {"animCurveTA", kAnimCurve, kOutput, animCurve, NODE_REFERENCE("animCurveTA")},
    {"animCurveTL", kAnimCurve, kOutput, animCurve, NODE_REFERENCE("animCurveTL")},
    {"animCurveTU", kAnimCurve, kOutput, animCurve, NODE_REFERENCE("animCurveTU")},
    // Matrices and vectors (issue 19; frontend/MayaMatrixNodes.h).
    {"decomposeMatrix", kDecomposeMatrix, kDecomposeMatrixOut, matrix_nodes::decomposeMatrix,
     NODE_REFERENCE("decomposeMatrix")},
    {"composeMatrix", kComposeMatrix, kOutputMatrixOut, matrix_nodes::composeMatrix,
     "https://help.autodesk.com/cloudhelp/2027/ENU/Maya-Tech-Docs/Nodes/composeMatrix.html"},
    {"multMatrix", kMultMatrix, kMatrixSumOut, matrix_nodes::multMatrix, NODE_REFERENCE("multMatrix")},
    {"inverseMatrix", kMatrixToMatrix, kOutputMatrixOut, matrix_nodes::inverseMatrix, NODE_REFERENCE("inverseMatrix")},
    {"transposeMatrix", kMatrixToMatrix, kOutputMatrixOut, matrix_nodes::transposeMatrix,
     NODE_REFERENCE("transposeMatrix")},
    {"fourByFourMatrix", kFourByFourMatrix, kFourByFourOut, matrix_nodes::fourByFourMatrix,
     "https://help.autodesk.com/cloudhelp/2023/ENU/Maya-Basics/files/GUID-B290C3E6-95BC-4299-BC0D-169EADDE6319.htm"},
    {"pointMatrixMult", kPointMatrixMult, kXyzOut, matrix_nodes::pointMatrixMult,
     "https://help.autodesk.com/cloudhelp/2023/ENU/Maya-Tech-Docs/Nodes/pointMatrixMult.html"},
    {"vectorProduct", kVectorProduct, kXyzOut, matrix_nodes::vectorProduct,
     "https://help.autodesk.com/cloudhelp/2016/CHS/Maya-Tech-Docs/Nodes/vectorProduct.html"},
    {"distanceBetween", kDistanceBetween, kDistanceOut, matrix_nodes::distanceBetween,
     "https://help.autodesk.com/cloudhelp/2027/CHS/Maya-Tech-Docs/Nodes/distanceBetween.html"},
    {"angleBetween", kAngleBetween, kAngleBetweenOut, matrix_nodes::angleBetween,
     "https://help.autodesk.com/cloudhelp/2016/CHS/Maya-Tech-Docs/Nodes/angleBetween.html"},
    {"floatMath", kFloatMath, kOutFloat, matrix_nodes::floatMath, ""},
    {"floatCondition", kFloatCondition, kOutFloat, matrix_nodes::floatCondition, ""},
    // Constraints (issue 19; frontend/MayaConstraints.h).
    {"pointConstraint", kPointConstraint, kConstraintTranslateOut, constraints::pointConstraint,
     NODE_REFERENCE("pointConstraint")},
    {"orientConstraint", kOrientConstraint, kConstraintRotateOut, constraints::orientConstraint,
     NODE_REFERENCE("orientConstraint")},
    {"parentConstraint", kParentConstraint, kParentConstraintOut, constraints::parentConstraint,
     NODE_REFERENCE("parentConstraint")},
    {"scaleConstraint", kScaleConstraint, kConstraintScaleOut, constraints::scaleConstraint,
     NODE_REFERENCE("scaleConstraint")},
    {"aimConstraint", kAimConstraint, kConstraintRotateOut, constraints::aimConstraint,
     NODE_REFERENCE("aimConstraint")},
};

#undef NODE_REFERENCE

} // namespace

const MayaNodeType *findMayaNodeType(std::string_view type) {
  for (const MayaNodeType &t : kNodeTypes)
    if (t.type == type)
      return &t;
  return nullptr;
}

std::span<const MayaNodeType> mayaNodeTypes() { return kNodeTypes; }

const MayaNodeAttr *findMayaNodeAttr(const MayaNodeType &type, std::string_view name) {
  for (const MayaNodeAttr &a : type.attrs)
    if (a.shortName == name || a.longName == name)
      return &a;
  return nullptr;
}

std::string matrixElementKey(std::string_view matrix, unsigned k) {
  std::string key(matrix);
  key += ".m";
  key += static_cast<char>('0' + k / 4 % 4);
  key += static_cast<char>('0' + k % 4);
  return key;
}

bool splitMatrixElementKey(std::string_view key, std::string &matrix, unsigned &k) {
  const size_t n = key.size();
  if (n < 5 || key.compare(n - 4, 2, ".m") != 0 || key[n - 2] < '0' || key[n - 2] > '3' ||
      key[n - 1] < '0' || key[n - 1] > '3')
    return false;
  matrix = std::string(key.substr(0, n - 4));
  k = static_cast<unsigned>((key[n - 2] - '0') * 4 + (key[n - 1] - '0'));
  return true;
}

std::string appendMayaAttrPart(std::string path, std::string_view longName) {
  if (!path.empty() && path.back() == ']') {
    path += '.';
  } else {
    const size_t dot = path.rfind('.');
    path.erase(dot == std::string::npos ? 0 : dot + 1);
  }
  return path.append(longName);
}

std::string canonicalMayaPlug(std::string_view nodeType, std::string_view plug) {
  const MayaNodeType *type = findMayaNodeType(nodeType);
  const size_t dot = plug.find('.');
  std::vector<MayaAttrPart> parts;
  if (!type || dot == std::string_view::npos || plug.substr(dot + 1, 1) == "." ||
      !parseMayaAttr(plug.substr(dot + 1), parts))
    return canonicalPlugName(plug);
  std::string path;
  for (const MayaAttrPart &p : parts) {
    const MayaNodeAttr *row = findMayaNodeAttr(*type, p.name);
    if (!row)
      return canonicalPlugName(plug);
    path = appendMayaAttrPart(std::move(path), row->longName);
    if (p.indexed)
      path += "[" + std::to_string(p.first) +
              (p.last != p.first ? ":" + std::to_string(p.last) : std::string()) + "]";
  }
  std::string_view node = plug.substr(0, dot);
  if (!node.empty() && node[0] == ':')
    node.remove_prefix(1); // the root namespace: the node's own name
  return std::string(node) + "." + path;
}

} // namespace rigc::frontend
