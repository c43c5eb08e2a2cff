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

namespace rigc::ir {

/// Parses the whole buffer `fileId`. Returns false (after diagnosing) on error.
bool parseModule(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag, Module &out);

} // namespace rigc::ir
