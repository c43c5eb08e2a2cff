#include "support/Diagnostics.h"

#include <algorithm>
#include <fstream>
#include <ostream>
#include <sstream>

namespace rigc {

uint32_t SourceManager::addBuffer(std::string name, std::string text) {
  Buffer b;
  b.name = std::move(name);
  b.text = std::move(text);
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

uint32_t SourceManager::addFile(const std::string &path, std::string &error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open file '" + path + "'";
    return 0;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) {
    error = "cannot read file '" + path + "'";
    return 0;
  }
  return addBuffer(path, ss.str());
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
  size_t start = b.lineStarts[line - 1];
  size_t end = start;
  while (end < b.text.size() && b.text[end] != '\n' && b.text[end] != '\r')
    ++end;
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

static const char *severityName(Severity s) {
  switch (s) {
  case Severity::Error: return "error";
  case Severity::Warning: return "warning";
  case Severity::Note: return "note";
  }
  return "error";
}

void DiagnosticEngine::report(Severity sev, SourceLoc loc, const std::string &message,
                              unsigned length) {
  if (sev == Severity::Warning && !warningsEnabled_)
    return;
  if (sev == Severity::Error)
    ++errors_;
  if (sev == Severity::Warning)
    ++warnings_;
  if (loc.fileId == 0) {
    os_ << "rigc: " << severityName(sev) << ": " << message << "\n";
    return;
  }
  os_ << sm_.name(loc.fileId);
  if (loc.line != 0)
    os_ << ":" << loc.line << ":" << loc.column;
  os_ << ": " << severityName(sev) << ": " << message << "\n";
  if (loc.line == 0)
    return;
  std::string_view line = sm_.lineText(loc.fileId, loc.line);
  // Tabs are kept in the caret line so the caret lines up in any terminal.
  std::string caret;
  for (uint32_t c = 1; c < loc.column && c - 1 < line.size(); ++c)
    caret += line[c - 1] == '\t' ? '\t' : ' ';
  caret += '^';
  for (unsigned i = 1; i < length && loc.column - 1 + i < line.size(); ++i)
    caret += '~';
  os_ << line << "\n" << caret << "\n";
}

void DiagnosticEngine::errorInFile(const std::string &file, const std::string &message) {
  ++errors_;
  os_ << (file.empty() ? std::string("rigc") : file) << ": error: " << message << "\n";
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
