//===- Diagnostics.h - source buffers and clang-style diagnostics ---------===//
//
// Every input rigc reads is registered with a SourceManager, which owns the
// text and can return any line of it. A SourceLoc names a file, a 1-based line
// and a 1-based column. DiagnosticEngine prints
//
//   file:line:col: error: message
//       the source line
//           ^
//
// to a stream, counts errors, and keeps going so that one run reports every
// error it finds. Tools exit 1 when errorCount() != 0 and write no output.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rigc {

/// A position in a registered buffer. fileId 0 means "no source".
struct SourceLoc {
  uint32_t fileId = 0;
  uint32_t line = 0;   ///< 1-based; 0 when unknown
  uint32_t column = 0; ///< 1-based; 0 when unknown

  bool valid() const { return fileId != 0 && line != 0; }
};

class SourceManager {
public:
  /// Registers a buffer and returns its id (never 0).
  uint32_t addBuffer(std::string name, std::string text);
  /// Reads a file from disk; returns 0 and sets `error` when it cannot be read.
  /// The path "-" is standard input, named "<stdin>" in diagnostics; it can be
  /// read once.
  uint32_t addFile(const std::string &path, std::string &error);

  const std::string &name(uint32_t fileId) const;
  const std::string &text(uint32_t fileId) const;
  /// The text of a 1-based line, without its line terminator.
  std::string_view lineText(uint32_t fileId, uint32_t line) const;
  /// The line:column of a byte offset into buffer `fileId` (columns count
  /// bytes, 1-based). Offsets past the end map to the end of the buffer.
  SourceLoc locForOffset(uint32_t fileId, size_t offset) const;
  /// The line a previous locForOffset call found, for a caller that asks
  /// about offsets in increasing order (a lexer): the next answer is then
  /// usually found by stepping a line or two instead of a binary search.
  struct LineHint {
    uint32_t fileId = 0;
    size_t line = 0; ///< 1-based; 0 when none
  };
  /// locForOffset, the same answer, starting from `hint` and updating it.
  SourceLoc locForOffset(uint32_t fileId, size_t offset, LineHint &hint) const;

private:
  struct Buffer {
    std::string name;
    std::string text;
    std::vector<size_t> lineStarts;
  };
  std::vector<Buffer> buffers_;
  bool stdinRead_ = false;
};

/// The path meaning standard input, and the name diagnostics give it.
inline constexpr const char *kStdinPath = "-";
inline constexpr const char *kStdinName = "<stdin>";

enum class Severity { Error, Warning, Note };

class DiagnosticEngine {
public:
  DiagnosticEngine(const SourceManager &sm, std::ostream &os) : sm_(sm), os_(os) {}

  /// `length` > 1 underlines that many columns with '~' after the caret
  /// (clipped at the end of the line).
  void report(Severity sev, SourceLoc loc, const std::string &message, unsigned length = 1);
  void error(SourceLoc loc, const std::string &message, unsigned length = 1) {
    report(Severity::Error, loc, message, length);
  }
  void warning(SourceLoc loc, const std::string &message, unsigned length = 1) {
    report(Severity::Warning, loc, message, length);
  }
  void note(SourceLoc loc, const std::string &message, unsigned length = 1) {
    report(Severity::Note, loc, message, length);
  }
  /// An error with no source position, printed as `rigc: error: message` or
  /// `file: error: message` when only the file is known.
  void errorInFile(const std::string &file, const std::string &message);

  unsigned errorCount() const { return errors_; }
  unsigned warningCount() const { return warnings_; }
  void setWarningsEnabled(bool on) { warningsEnabled_ = on; }

  const SourceManager &sources() const { return sm_; }

private:
  const SourceManager &sm_;
  std::ostream &os_;
  unsigned errors_ = 0;
  unsigned warnings_ = 0;
  bool warningsEnabled_ = true;
};

/// Levenshtein distance, for "did you mean" suggestions.
unsigned editDistance(std::string_view a, std::string_view b);

} // namespace rigc
