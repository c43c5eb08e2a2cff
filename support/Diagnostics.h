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
// Every warning has a name from support/Warnings.def and prints it,
// `warning: message [-Wdivision]`; each can be turned on or off, or made an
// error (`error: message [-Werror,-Wdivision]`). Past an error limit the
// engine prints clang's `fatal error: too many errors emitted, stopping now
// [-ferror-limit=]` once and drops everything after it; readers and lexers
// ask stopped() and give up, so a file of random bytes costs no more than
// its first errors. With color on, the parts of a diagnostic are colored as
// clang colors them (bold location and message, red error, magenta warning,
// cyan note, green caret).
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
  /// The path of every file addFile read, in order: the inputs no output of
  /// the run may replace (support/OutputFiles.h).
  const std::vector<std::string> &filesRead() const { return filesRead_; }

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
  std::vector<std::string> filesRead_;
  bool stdinRead_ = false;
};

/// The path meaning standard input, and the name diagnostics give it.
inline constexpr const char *kStdinPath = "-";
inline constexpr const char *kStdinName = "<stdin>";

enum class Severity { Error, Warning, Note };

/// Every warning rigc prints (support/Warnings.def).
enum class Warning : uint8_t {
#define WARNING(NAME, ID, DEFAULT, DESCRIPTION) ID,
#include "support/Warnings.def"
};

struct WarningInfo {
  Warning id;
  const char *name; ///< as in -WNAME
  bool onByDefault;
  const char *description;
};
/// The rows of support/Warnings.def, in order.
const std::vector<WarningInfo> &warningTable();
/// The row named `name` (no "-W"), or null.
const WarningInfo *findWarning(std::string_view name);
const WarningInfo &warningInfo(Warning id);

class DiagnosticEngine {
public:
  DiagnosticEngine(const SourceManager &sm, std::ostream &os);

  /// `length` > 1 underlines that many columns with '~' after the caret
  /// (clipped at the end of the line). A note belongs to the error or
  /// warning before it and is dropped when that one was.
  void error(SourceLoc loc, const std::string &message, unsigned length = 1) {
    report(Severity::Error, loc, message, length);
  }
  void note(SourceLoc loc, const std::string &message, unsigned length = 1) {
    report(Severity::Note, loc, message, length);
  }
  /// A named warning; printed only when `id` is enabled, as an error when
  /// it is one of the warnings made errors. SourceLoc{} prints `rigc: warning:`.
  void warning(Warning id, SourceLoc loc, const std::string &message, unsigned length = 1);
  /// An error with no source position, printed as `rigc: error: message` or
  /// `file: error: message` when only the file is known.
  void errorInFile(const std::string &file, const std::string &message);

  unsigned errorCount() const { return errors_; }
  unsigned warningCount() const { return warnings_; }

  /// -WNAME / -Wno-NAME. Defaults come from the table.
  void setWarningEnabled(Warning id, bool on);
  bool warningEnabled(Warning id) const;
  /// -Werror=NAME (also enables it) / -Wno-error=NAME (keeps it a warning under -Werror).
  void setWarningAsError(Warning id, bool on);
  /// -Werror: every enabled warning not excepted by -Wno-error=NAME is an error.
  void setWarningsAsErrors(bool on) { allWarningsAsErrors_ = on; }
  /// -w: false silences every warning, whatever else is enabled.
  void setWarningsEnabled(bool on) { warningsEnabled_ = on; }

  /// ANSI colors as clang prints them (the tools decide: --color).
  void setColor(bool on) { color_ = on; }
  /// Stop after `limit` errors (0: never). The next error prints the fatal
  /// "too many errors" line instead, and every diagnostic after it is dropped.
  void setErrorLimit(unsigned limit) { errorLimit_ = limit; }
  unsigned errorLimit() const { return errorLimit_; }
  /// The error limit was reached: nothing more will be printed, so a reader
  /// may stop reading.
  bool stopped() const { return stopped_; }

  /// While muted, errors (and their notes) are dropped and not counted;
  /// warnings still print. For a second look at input already diagnosed as
  /// wrong, to report its warnings without the errors that follow from the
  /// first ones.
  void setErrorsMuted(bool muted) { errorsMuted_ = muted; }

  const SourceManager &sources() const { return sm_; }

private:
  /// Errors and notes (a warning needs its name: warning()).
  void report(Severity sev, SourceLoc loc, const std::string &message, unsigned length);
  enum class Style { Location, Message, Error, Warning, Note, Caret };
  void print(Severity shown, SourceLoc loc, const std::string &message, unsigned length,
             const std::string &flag);
  void printSourceLine(SourceLoc loc, unsigned length);
  /// Starts `style` (with color on); end() resets.
  std::string begin(Style style) const;
  std::string end() const;
  /// Counts an error; false (after the fatal line, once) when past the limit.
  bool admitError();

  const SourceManager &sm_;
  std::ostream &os_;
  unsigned errors_ = 0;
  unsigned warnings_ = 0;
  bool warningsEnabled_ = true;
  bool allWarningsAsErrors_ = false;
  std::vector<char> enabled_;   ///< [Warning]
  std::vector<char> asError_;   ///< [Warning]: 0 as -Werror says, 1 error, 2 never an error
  bool color_ = false;
  unsigned errorLimit_ = 0;
  bool stopped_ = false;
  bool errorsMuted_ = false;
  bool lastDropped_ = false; ///< the last error or warning was not printed (nor its notes)
};

/// Levenshtein distance, for "did you mean" suggestions.
unsigned editDistance(std::string_view a, std::string_view b);

} // namespace rigc
