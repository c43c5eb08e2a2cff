//===- Verifier.h - IR invariants ------------------------------------------===//
//
// Checks: every op has its arity; operands refer to earlier instructions
// (SSA, no cycles); input indices are below inputs.size(); constants and
// inputs have no operands; every output has a value defined in the body;
// function names are unique in a module.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"

#include <string>

namespace rigc::ir {

/// Returns true when `f` is well formed; otherwise false and a message naming
/// the function, the instruction (%N) and what is wrong.
bool verify(const Function &f, std::string &error);
/// Verifies every function and name uniqueness; reports each failure as an
/// error at the function's location (or without one).
bool verify(const Module &m, DiagnosticEngine &diag);

} // namespace rigc::ir
