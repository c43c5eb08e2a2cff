//===- Interpreter.cpp - the reference evaluator -----------------------------===//
//
// Runs a function's body top to bottom: SSA order means every operand is
// computed before its use, so one pass over a value array suffices. Each op
// is one call into rigc::sem (runtime/include/rigc/OpSemantics.h), the same
// definitions the VM and the constant folder use, so all three agree bit for
// bit. The switch in evaluateOp names every op and has no default: adding an
// op to Ops.def without giving it a meaning here is a -Wswitch warning.
//
//===----------------------------------------------------------------------===//
#include "ir/Interpreter.h"

#include "rigc/OpSemantics.h"

#include <cmath>
#include <limits>

namespace rigc::ir {

float evaluateOp(Op op, std::span<const float> x) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  if (static_cast<unsigned>(op) >= kNumOps || x.size() < arity(op))
    return nan; // malformed call: never read past the operands
  switch (op) {
  // Leaves carry their value in the instruction, not in operands.
  case Op::Const: return nan;
  case Op::Input: return nan;
  case Op::Add: return sem::add(x[0], x[1]);
  case Op::Sub: return sem::sub(x[0], x[1]);
  case Op::Mul: return sem::mul(x[0], x[1]);
  case Op::Div: return sem::div(x[0], x[1]);
  case Op::IDiv: return sem::idiv(x[0], x[1]);
  case Op::Rem: return sem::rem(x[0], x[1]);
  case Op::Neg: return sem::neg(x[0]);
  case Op::MAdd: return sem::madd(x[0], x[1], x[2]);
  case Op::MSub: return sem::msub(x[0], x[1], x[2]);
  case Op::NMSub: return sem::nmsub(x[0], x[1], x[2]);
  case Op::CmpEq: return sem::cmpeq(x[0], x[1]);
  case Op::CmpNe: return sem::cmpne(x[0], x[1]);
  case Op::CmpGt: return sem::cmpgt(x[0], x[1]);
  case Op::CmpGe: return sem::cmpgte(x[0], x[1]);
  case Op::CmpLt: return sem::cmplt(x[0], x[1]);
  case Op::CmpLe: return sem::cmplte(x[0], x[1]);
  case Op::And: return sem::land(x[0], x[1]);
  case Op::Or: return sem::lor(x[0], x[1]);
  case Op::Not: return sem::lnot(x[0]);
  case Op::Select: return sem::select(x[0], x[1], x[2]);
  case Op::Abs: return sem::abs(x[0]);
  case Op::Sign: return sem::sign(x[0]);
  case Op::Min: return sem::min(x[0], x[1]);
  case Op::Max: return sem::max(x[0], x[1]);
  case Op::Clamp: return sem::clamp(x[0], x[1], x[2]);
  case Op::Linstep: return sem::linstep(x[0], x[1], x[2]);
  case Op::Smoothstep: return sem::smoothstep(x[0], x[1], x[2]);
  case Op::Hermite: return sem::hermite(x[0], x[1], x[2], x[3], x[4]);
  case Op::Sin: return sem::sin(x[0]);
  case Op::Cos: return sem::cos(x[0]);
  case Op::Tan: return sem::tan(x[0]);
  case Op::Sind: return sem::sind(x[0]);
  case Op::Cosd: return sem::cosd(x[0]);
  case Op::Tand: return sem::tand(x[0]);
  case Op::Asin: return sem::asin(x[0]);
  case Op::Acos: return sem::acos(x[0]);
  case Op::Atan: return sem::atan(x[0]);
  case Op::Asind: return sem::asind(x[0]);
  case Op::Acosd: return sem::acosd(x[0]);
  case Op::Atand: return sem::atand(x[0]);
  case Op::Atan2: return sem::atan2(x[0], x[1]);
  case Op::Atan2d: return sem::atan2d(x[0], x[1]);
  case Op::Hypot: return sem::hypot(x[0], x[1]);
  case Op::Sqrt: return sem::sqrt(x[0]);
  case Op::Pow: return sem::pow(x[0], x[1]);
  case Op::Exp: return sem::exp(x[0]);
  case Op::Log: return sem::log(x[0]);
  case Op::Log10: return sem::log10(x[0]);
  case Op::Floor: return sem::floor(x[0]);
  case Op::Ceil: return sem::ceil(x[0]);
  case Op::Round: return sem::round(x[0]);
  case Op::Trunc: return sem::trunc(x[0]);
  case Op::DegToRad: return sem::deg_to_rad(x[0]);
  case Op::RadToDeg: return sem::rad_to_deg(x[0]);
  }
  return nan;
}

std::vector<float> interpret(const Function &f, std::span<const float> inputs) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> values(f.body.size(), nan);
  float operands[8];
  for (size_t v = 0; v < f.body.size(); ++v) {
    const Instr &in = f.body[v];
    if (in.op == Op::Const) {
      values[v] = in.imm;
    } else if (in.op == Op::Input) {
      values[v] = in.index < inputs.size() ? inputs[in.index] : nan;
    } else {
      // Unverified IR (a bad operand) yields NaN rather than a wild read.
      size_t n = in.operands.size();
      bool ok = n <= std::size(operands);
      for (size_t k = 0; ok && k < n; ++k) {
        ok = in.operands[k] < v;
        if (ok)
          operands[k] = values[in.operands[k]];
      }
      values[v] = ok ? evaluateOp(in.op, std::span<const float>(operands, n)) : nan;
    }
  }
  std::vector<float> result;
  result.reserve(f.outputs.size());
  for (const OutputDecl &o : f.outputs)
    result.push_back(o.value == kNoValue ? o.init : o.value < values.size() ? values[o.value] : nan);
  return result;
}

} // namespace rigc::ir
