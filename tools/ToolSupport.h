//===- ToolSupport.h - what every rigc subcommand shares ---------------------===//
//
// Reading inputs into a verified module, writing an output file only when the
// whole run succeeded (never a partial file), and reading `--inputs` JSON with
// diagnostics that point at the offending line.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "frontend/Frontend.h"
#include "ir/IR.h"
#include "support/Diagnostics.h"

#include <map>
#include <string>
#include <vector>

namespace rigc::tools {

/// Reads expression files (any format the frontend reads, as `options` say)
/// and lowers each expression to one function of `module`, giving functions
/// unique names. Returns false after diagnosing.
bool loadExpressionFiles(const std::vector<std::string> &paths, SourceManager &sm,
                         DiagnosticEngine &diag, ir::Module &module,
                         const frontend::ReadOptions &options = {});

/// Writes `data` to `path` through a temporary file renamed into place, so a
/// failed run never leaves a partial file. "-" or "" means stdout.
bool writeOutput(const std::string &path, const std::string &data, DiagnosticEngine &diag);

/// Reads a JSON object of plug name -> number. Syntax errors and non-numeric
/// values are reported at their line:col in the file.
bool readInputValues(const std::string &path, SourceManager &sm, DiagnosticEngine &diag,
                     std::map<std::string, float> &values);

/// Formats plug -> value as a JSON object with sorted keys, one per line; the
/// numbers are the shortest spellings that read back as the same float32.
std::string formatOutputValues(const std::map<std::string, float> &values);

} // namespace rigc::tools
