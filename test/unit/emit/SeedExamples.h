//===- SeedExamples.h - the seed's examples A, B, C as hand-built IR --------===//
//
// Built with FunctionBuilder exactly as the compiled forms on the slides read
// (READING.md), so the emitters are tested without the frontend or passes.
// Division by a constant k appears as multiplication by the float32 1/k.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"

namespace rigc::emittest {

using ir::Op;

/// A: madd(.i[3], 1/20, madd(.i[2], 1/50, madd(.i[1], 1/30, madd(.i[0], 1/-30, -12))))
inline ir::Function seedExampleA() {
  ir::Function f;
  f.name = "RightShoulderTop_AUTO_translateX";
  f.source = "if (.I[0]<0){.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}"
             "else{.O[0] = -12 + (.I[0]/-30) + (.I[1]/30) + (.I[2]/50) + (.I[3]/20);}";
  f.inputs = {{"RightShoulder.rotateY"}, {"RightShoulder.rotateZ"}, {"RightArm.rotateX"},
              {"RightArm.rotateZ"}};
  ir::FunctionBuilder b(f);
  ir::ValueId i0 = b.input(0), i1 = b.input(1), i2 = b.input(2), i3 = b.input(3);
  ir::ValueId t = b.op(Op::MAdd, {i0, b.constant(1.0f / -30.0f), b.constant(-12.0f)});
  t = b.op(Op::MAdd, {i1, b.constant(1.0f / 30.0f), t});
  t = b.op(Op::MAdd, {i2, b.constant(1.0f / 50.0f), t});
  t = b.op(Op::MAdd, {i3, b.constant(1.0f / 20.0f), t});
  f.outputs = {{"RightShoulderTop_AUTO.translateX", 0.0f, t}};
  return f;
}

/// B: select(cmplt(.i[0], 0), madd(.i[2], 1/-40, madd(.i[0], 1/-5, mul(.i[1], 1/-3))),
///                           madd(.i[2], 1/-40, madd(.i[0], 1/3, mul(.i[1], 1/-3))))
/// with each constant a separate instruction, as a frontend writes them.
inline ir::Function seedExampleB() {
  ir::Function f;
  f.name = "RightShoulderTop_AUTO_rotateX";
  f.source = "if (.I[0]<0){.O[0] =(.I[0]/-5)+(.I[1]/-3)+(.I[2]/-40);}"
             "else{.O[0] =(.I[0]/3)+(.I[1]/-3)+(.I[2]/-40);}";
  f.inputs = {{"RightShoulder.rotateY"}, {"RightShoulder.rotateZ"}, {"RightArm.rotateX"}};
  ir::FunctionBuilder b(f);
  ir::ValueId i0 = b.input(0), i1 = b.input(1), i2 = b.input(2);
  ir::ValueId cond = b.op(Op::CmpLt, {i0, b.constant(0.0f)});
  ir::ValueId thenValue = b.op(
      Op::MAdd, {i2, b.constant(1.0f / -40.0f),
                 b.op(Op::MAdd, {i0, b.constant(1.0f / -5.0f),
                                 b.op(Op::Mul, {i1, b.constant(1.0f / -3.0f)})})});
  ir::ValueId elseValue = b.op(
      Op::MAdd, {i2, b.constant(1.0f / -40.0f),
                 b.op(Op::MAdd, {i0, b.constant(1.0f / 3.0f),
                                 b.op(Op::Mul, {i1, b.constant(1.0f / -3.0f)})})});
  f.outputs = {{"RightShoulderTop_AUTO.rotateX", 0.0f,
                b.op(Op::Select, {cond, thenValue, elseValue})}};
  return f;
}

/// C: select(cmpgte(.i[0], 25), madd(sub(.i[0], 25), 1/4, mul(.i[1], 1/-60)), mul(.i[1], 1/-60)),
/// the shared mul(.i[1], 1/-60) one value used twice.
inline ir::Function seedExampleC() {
  ir::Function f;
  f.name = "Branching";
  f.source = "if(.I[0]>=25){.O[0]=((.I[0]-25)/4)+(.I[1]/-60);}else{.O[0]=(.I[1]/-60);}";
  f.inputs = {{"Knee.rotateX"}, {"Hip.rotateX"}};
  ir::FunctionBuilder b(f);
  ir::ValueId i0 = b.input(0), i1 = b.input(1), c25 = b.constant(25.0f);
  ir::ValueId shared = b.op(Op::Mul, {i1, b.constant(1.0f / -60.0f)});
  ir::ValueId thenValue =
      b.op(Op::MAdd, {b.op(Op::Sub, {i0, c25}), b.constant(0.25f), shared});
  ir::ValueId value = b.op(Op::Select, {b.op(Op::CmpGe, {i0, c25}), thenValue, shared});
  f.outputs = {{"Knee_AUTO.rotateX", 0.0f, value}};
  return f;
}

} // namespace rigc::emittest
