//===- Parser.h - read textual IR ----------------------------------------===//
//
// Reads the form ir/Printer.h writes. Value names are `%` followed by digits
// or identifier characters; each must be defined once, before its use, and is
// renumbered by position. Errors are reported through the DiagnosticEngine
// with file:line:col and a caret; the parser reports every error it can and
// never crashes on any input.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"

#include <string>

namespace rigc::ir {

/// Parses the whole buffer `fileId`. Returns false (after diagnosing) on error.
bool parseModule(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag, Module &out);

/// Convenience for tests and tools: parses `text` as a buffer named
/// `bufferName`; the rendered diagnostics (empty on success) go to `diagnostics`.
/// The SourceLocs in `out` refer to a SourceManager that no longer exists.
bool parseModuleText(const std::string &text, Module &out, std::string &diagnostics,
                     const std::string &bufferName = "<ir>");

} // namespace rigc::ir
