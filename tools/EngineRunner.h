//===- EngineRunner.h - run a .rigb on the VM for `rigc eval` ------------------===//
//
// `rigc eval --engine=vm-recursive|vm-iterative` (after compiling to a .rigb in
// memory) and `rigc eval FILE.rigb` both end here: load the buffer with the
// runtime verifier, fill the flat channel array from named input values,
// evaluate every expression in the file's dependency order, and return every
// output plug's value by name.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "support/Diagnostics.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rigc::tools {

/// Evaluates `rigb` with the recursive (`recursive`) or the iterative VM.
/// Every plug the rig reads and no expression writes needs a value in
/// `inputs` (each missing one is an error naming it); other entries of
/// `inputs` are ignored. `outputs` gets one entry per output plug. A file the
/// verifier refuses is an error with its message. Returns false after
/// diagnosing.
bool evaluateRigWithVm(const std::vector<uint8_t> &rigb, bool recursive,
                       const std::map<std::string, float> &inputs,
                       std::map<std::string, float> &outputs, DiagnosticEngine &diag);

/// Reads a whole file into `bytes`; false after diagnosing when it cannot.
bool readBinaryFile(const std::string &path, std::vector<uint8_t> &bytes, DiagnosticEngine &diag);

/// Does `bytes` start with the .rigb magic? (`rigc eval` picks the engine input by it.)
bool looksLikeRigFile(const std::vector<uint8_t> &bytes);

} // namespace rigc::tools
