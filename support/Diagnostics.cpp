#include "support/Diagnostics.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>

namespace rigc {

uint32_t SourceManager::addBuffer(std::string name, std::string text) {
  Buffer b;
  b.name = std::move(name);
  b.text = std::move(text);
  // A UTF-8 byte order mark (Windows editors write one) is not text: drop it,
  // so columns count from the first visible character and carets line up
  // under the printed source line.
  if (b.text.size() >= 3 && b.text.compare(0, 3, "\xEF\xBB\xBF") == 0)
    b.text.erase(0, 3);
  b.lineStarts.push_back(0);
  for (size_t i = 0; i < b.text.size(); ++i) {
    // "\r\n", "\n" and a lone "\r" all end a line.
    if (b.text[i] == '\n') {
      b.lineStarts.push_back(i + 1);
    } else if (b.text[i] == '\r') {
      if (i + 1 < b.text.size() && b.text[i + 1] == '\n')
        ++i;
      b.lineStarts.push_back(i + 1);
    }
  }
  buffers_.push_back(std::move(b));
  return static_cast<uint32_t>(buffers_.size());
}

namespace {
/// Reads `file` in chunks and stops past `maxBytes`, so a huge (or endless,
/// e.g. a pipe) input is refused with a message instead of exhausting memory.
/// stdio, not iostreams: a read error is a return value here, never an
/// exception (a std::ifstream read through a streambuf iterator throws).
bool readOpenFile(std::FILE *file, const std::string &name, size_t maxBytes, std::string &bytes,
                  std::string &error) {
  char chunk[1 << 16];
  size_t n;
  while ((n = std::fread(chunk, 1, sizeof chunk, file)) > 0) {
    bytes.append(chunk, n);
    if (bytes.size() > maxBytes) {
      bytes.clear();
      error = "file '" + name + "' is larger than " + std::to_string(maxBytes >> 20) +
              " MiB, the limit for one input";
      return false;
    }
  }
  if (std::ferror(file)) {
    const int code = errno;
    bytes.clear();
    error = "cannot read file '" + name + "'" + (code ? std::string(": ") + std::strerror(code) : "");
    return false;
  }
  return true;
}
} // namespace

bool readWholeFile(const std::string &path, size_t maxBytes, std::string &bytes,
                   std::string &error) {
  bytes.clear();
  // A directory opens like a file and fails only when read: say what it is.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    error = "'" + path + "' is a directory, not a file";
    return false;
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE *)> file(std::fopen(path.c_str(), "rb"),
                                                        std::fclose);
  if (!file) {
    error = "cannot open file '" + path + "'";
    return false;
  }
  return readOpenFile(file.get(), path, maxBytes, bytes, error);
}

uint32_t SourceManager::addFile(const std::string &path, std::string &error) {
  filesRead_.push_back(path);
  std::string text;
  if (path == kStdinPath) {
    if (stdinRead_) {
      error = "standard input ('-') can be read only once";
      return 0;
    }
    stdinRead_ = true;
    if (!readOpenFile(stdin, kStdinName, kMaxSourceFileBytes, text, error))
      return 0;
    return addBuffer(kStdinName, std::move(text));
  }
  if (!readWholeFile(path, kMaxSourceFileBytes, text, error))
    return 0;
  return addBuffer(path, std::move(text));
}

const std::string &SourceManager::name(uint32_t fileId) const {
  static const std::string none = "<unknown>";
  if (fileId == 0 || fileId > buffers_.size())
    return none;
  return buffers_[fileId - 1].name;
}

const std::string &SourceManager::text(uint32_t fileId) const {
  static const std::string none;
  if (fileId == 0 || fileId > buffers_.size())
    return none;
  return buffers_[fileId - 1].text;
}

std::string_view SourceManager::lineText(uint32_t fileId, uint32_t line) const {
  if (fileId == 0 || fileId > buffers_.size() || line == 0)
    return {};
  const Buffer &b = buffers_[fileId - 1];
  if (line > b.lineStarts.size())
    return {};
  // The next line's start bounds this one, so a diagnostic costs nothing per
  // byte of its line (a scan to the terminator made a million warnings on
  // one 10 MB line quadratic: 12 minutes).
  size_t start = b.lineStarts[line - 1];
  size_t end = line < b.lineStarts.size() ? b.lineStarts[line] : b.text.size();
  while (end > start && (b.text[end - 1] == '\n' || b.text[end - 1] == '\r'))
    --end;
  return std::string_view(b.text).substr(start, end - start);
}

SourceLoc SourceManager::locForOffset(uint32_t fileId, size_t offset) const {
  if (fileId == 0 || fileId > buffers_.size())
    return {};
  const Buffer &b = buffers_[fileId - 1];
  offset = std::min(offset, b.text.size());
  // The last line start not after `offset`.
  auto it = std::upper_bound(b.lineStarts.begin(), b.lineStarts.end(), offset);
  size_t line = static_cast<size_t>(it - b.lineStarts.begin());
  size_t column = offset - b.lineStarts[line - 1] + 1;
  return SourceLoc{fileId, static_cast<uint32_t>(line), static_cast<uint32_t>(column)};
}

SourceLoc SourceManager::locForOffset(uint32_t fileId, size_t offset, LineHint &hint) const {
  if (fileId == 0 || fileId > buffers_.size())
    return {};
  const Buffer &b = buffers_[fileId - 1];
  offset = std::min(offset, b.text.size());
  if (hint.fileId == fileId && hint.line != 0 && hint.line <= b.lineStarts.size() &&
      b.lineStarts[hint.line - 1] <= offset) {
    // The last line start not after `offset`, a few steps on from the hint.
    size_t line = hint.line;
    for (unsigned step = 0; step < 8; ++step) {
      if (line == b.lineStarts.size() || b.lineStarts[line] > offset) {
        hint.line = line;
        size_t column = offset - b.lineStarts[line - 1] + 1;
        return SourceLoc{fileId, static_cast<uint32_t>(line), static_cast<uint32_t>(column)};
      }
      ++line;
    }
  }
  SourceLoc loc = locForOffset(fileId, offset);
  hint.fileId = fileId;
  hint.line = loc.line;
  return loc;
}

const std::vector<WarningInfo> &warningTable() {
  static const std::vector<WarningInfo> table = {
#define WARNING(NAME, ID, DEFAULT, DESCRIPTION) {Warning::ID, NAME, DEFAULT, DESCRIPTION},
#include "support/Warnings.def"
  };
  return table;
}

const WarningInfo *findWarning(std::string_view name) {
  for (const WarningInfo &w : warningTable())
    if (name == w.name)
      return &w;
  return nullptr;
}

const WarningInfo &warningInfo(Warning id) { return warningTable()[static_cast<size_t>(id)]; }

DiagnosticEngine::DiagnosticEngine(const SourceManager &sm, std::ostream &os)
    : sm_(sm), os_(os), asError_(warningTable().size(), 0) {
  for (const WarningInfo &w : warningTable())
    enabled_.push_back(w.onByDefault);
}

void DiagnosticEngine::setWarningEnabled(Warning id, bool on) {
  enabled_[static_cast<size_t>(id)] = on;
}

bool DiagnosticEngine::warningEnabled(Warning id) const {
  return warningsEnabled_ && enabled_[static_cast<size_t>(id)];
}

void DiagnosticEngine::setWarningAsError(Warning id, bool on) {
  asError_[static_cast<size_t>(id)] = on ? 1 : 2;
  if (on)
    setWarningEnabled(id, true);
}

namespace {
const char *severityName(Severity s) {
  switch (s) {
  case Severity::Error: return "error";
  case Severity::Warning: return "warning";
  case Severity::Note: return "note";
  }
  return "error";
}
} // namespace

// The escape sequences clang writes (llvm::raw_ostream::changeColor with
// bold, then resetColor), so a terminal shows rigc's diagnostics as it shows
// clang's.
std::string DiagnosticEngine::begin(Style style) const {
  if (!color_)
    return "";
  switch (style) {
  case Style::Location:
  case Style::Message: return "\033[1m";
  case Style::Error: return "\033[0;1;31m";
  case Style::Warning: return "\033[0;1;35m";
  case Style::Note: return "\033[0;1;36m";
  case Style::Caret: return "\033[0;1;32m";
  }
  return "";
}

std::string DiagnosticEngine::end() const { return color_ ? "\033[0m" : ""; }

bool DiagnosticEngine::admitError() {
  if (stopped_)
    return false;
  if (errorLimit_ != 0 && errors_ >= errorLimit_) {
    // Like clang: one fatal line, then silence, and the reader stops.
    ++errors_;
    stopped_ = true;
    os_ << begin(Style::Location) << "rigc: " << end() << begin(Style::Error)
        << "fatal error: " << end() << begin(Style::Message)
        << "too many errors emitted, stopping now [-ferror-limit=]" << end() << "\n";
    return false;
  }
  ++errors_;
  return true;
}

void DiagnosticEngine::report(Severity sev, SourceLoc loc, const std::string &message,
                              unsigned length) {
  if (sev == Severity::Note) {
    if (!lastDropped_ && !stopped_)
      print(Severity::Note, loc, message, length, "");
    return;
  }
  // A muted error is neither printed nor counted.
  lastDropped_ = errorsMuted_ || !admitError();
  if (!lastDropped_)
    print(Severity::Error, loc, message, length, "");
}

void DiagnosticEngine::warning(Warning id, SourceLoc loc, const std::string &message,
                               unsigned length) {
  lastDropped_ = true;
  if (stopped_ || !warningEnabled(id))
    return;
  size_t index = static_cast<size_t>(id);
  bool asError = asError_[index] == 1 || (allWarningsAsErrors_ && asError_[index] == 0);
  std::string name = warningInfo(id).name;
  if (asError) {
    if (!admitError())
      return;
    print(Severity::Error, loc, message, length, "[-Werror,-W" + name + "]");
  } else {
    ++warnings_;
    print(Severity::Warning, loc, message, length, "[-W" + name + "]");
  }
  lastDropped_ = false;
}

void DiagnosticEngine::print(Severity shown, SourceLoc loc, const std::string &message,
                             unsigned length, const std::string &flag) {
  Style style = shown == Severity::Error     ? Style::Error
                : shown == Severity::Warning ? Style::Warning
                                             : Style::Note;
  std::string where = loc.fileId == 0 ? std::string("rigc") : sm_.name(loc.fileId);
  if (loc.fileId != 0 && loc.line != 0)
    where += ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column);
  os_ << begin(Style::Location) << where << ": " << end() << begin(style) << severityName(shown)
      << ": " << end() << begin(Style::Message) << message << (flag.empty() ? "" : " " + flag)
      << end() << "\n";
  if (loc.fileId != 0 && loc.line != 0)
    printSourceLine(loc, length);
}

void DiagnosticEngine::printSourceLine(SourceLoc loc, unsigned length) {
  std::string_view line = sm_.lineText(loc.fileId, loc.line);
  // A very long line (an XML export on one line, a generated file) is shown
  // as a window around the column, marked with "...", so one diagnostic
  // cannot print megabytes of source and padding.
  constexpr size_t kShownBefore = 256, kShownLine = 512;
  size_t column = loc.column == 0 ? 0 : loc.column - 1; // 0-based byte in `line`
  std::string prefix, suffix;
  if (line.size() > kShownLine) {
    size_t begin = column > kShownBefore ? std::min(column - kShownBefore, line.size()) : 0;
    size_t end = std::min(line.size(), begin + kShownLine);
    if (begin > 0)
      prefix = "...";
    if (end < line.size())
      suffix = "...";
    line = line.substr(begin, end - begin);
    column -= std::min(column, begin);
  }
  // Tabs are kept in the caret line so the caret lines up in any terminal.
  std::string indent(prefix.size(), ' ');
  for (size_t c = 0; c < column && c < line.size(); ++c)
    indent += line[c] == '\t' ? '\t' : ' ';
  std::string caret = "^";
  for (unsigned i = 1; i < length && column + i < line.size(); ++i)
    caret += '~';
  os_ << prefix << line << suffix << "\n"
      << indent << begin(Style::Caret) << caret << end() << "\n";
}

void DiagnosticEngine::errorInFile(const std::string &file, const std::string &message) {
  lastDropped_ = errorsMuted_ || !admitError();
  if (lastDropped_)
    return;
  os_ << begin(Style::Location) << (file.empty() ? std::string("rigc") : file) << ": " << end()
      << begin(Style::Error) << "error: " << end() << begin(Style::Message) << message << end()
      << "\n";
}

unsigned editDistance(std::string_view a, std::string_view b) {
  std::vector<unsigned> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j)
    prev[j] = static_cast<unsigned>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<unsigned>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      unsigned sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

} // namespace rigc
