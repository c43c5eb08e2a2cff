//===- RigBench.h - a benchmark workload: one rig on every rigc engine ------===//
//
// What RigBench.cpp loads for each workload: the .rigb (verified by the
// runtime's loader), its FastProgram, the -O2 IR for the interpreter, and the
// generated C++ compiled into the benchmark binary.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"
#include "rigc/FastProgram.h"
#include "rigc/Program.h"

#include <random>
#include <string>
#include <vector>

namespace rigc::bench {

struct Rig {
  explicit Rig(const std::string &name);

  std::string name;
  std::vector<uint8_t> fileBytes;
  Program program;
  FastProgram fast;
  void (*generated)(float *) = nullptr; ///< the generated C++'s evaluateRig
  std::vector<uint32_t> inputPlugs;     ///< plugs no expression writes
  ir::Module module;                    ///< -O2 IR, for the interpreter
  std::vector<std::vector<uint32_t>> functionInputs, functionOutputs; ///< plug indices
  std::vector<size_t> order;

  /// A channel array: init values, every input uniform in [-90, 90].
  std::vector<float> randomPose(std::mt19937 &rng) const;
  void interpret(std::vector<float> &channels) const;
};

/// Loaded once per process: "Seed36", "Synthetic134" or "Synthetic255".
const Rig &rig(const std::string &name);

/// |value - reference| <= 1e-4 * max(1, |reference|): the suite's agreement rule.
bool closeEnough(float value, float reference);

} // namespace rigc::bench
