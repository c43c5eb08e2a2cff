#include "support/NameFilter.h"

namespace rigc {

namespace {
/// Matches the set at glob[i] ('[' ... ']') against `c`; sets `next` to the
/// index after it. False when the set is not closed (then '[' is literal).
bool matchSet(std::string_view glob, size_t i, char c, bool &matched, size_t &next) {
  size_t k = i + 1;
  bool negate = k < glob.size() && (glob[k] == '!' || glob[k] == '^');
  if (negate)
    ++k;
  bool found = false;
  bool first = true;
  for (; k < glob.size() && (first || glob[k] != ']'); first = false) {
    char lo = glob[k];
    if (k + 2 < glob.size() && glob[k + 1] == '-' && glob[k + 2] != ']') {
      char hi = glob[k + 2];
      found |= lo <= c && c <= hi;
      k += 3;
    } else {
      found |= lo == c;
      k += 1;
    }
  }
  if (k >= glob.size())
    return false;
  matched = found != negate;
  next = k + 1;
  return true;
}

/// One character of the glob at `i` against `c`, for every kind but '*'.
bool matchOne(std::string_view glob, size_t i, char c, size_t &next) {
  if (glob[i] == '?') {
    next = i + 1;
    return true;
  }
  if (glob[i] == '[') {
    bool matched = false;
    if (matchSet(glob, i, c, matched, next))
      return matched;
  }
  if (glob[i] == '\\' && i + 1 < glob.size()) {
    next = i + 2;
    return glob[i + 1] == c;
  }
  next = i + 1;
  return glob[i] == c;
}
} // namespace

bool globMatches(std::string_view glob, std::string_view text) {
  // The classic greedy match: on a mismatch, retry from the last '*' with
  // one more character swallowed by it. Only the last star needs retrying.
  size_t g = 0, t = 0;
  size_t starGlob = std::string_view::npos, starText = 0;
  while (t < text.size()) {
    if (g < glob.size() && glob[g] == '*') {
      starGlob = ++g;
      starText = t;
      continue;
    }
    size_t next = 0;
    if (g < glob.size() && matchOne(glob, g, text[t], next)) {
      g = next;
      ++t;
      continue;
    }
    if (starGlob == std::string_view::npos)
      return false;
    g = starGlob;
    t = ++starText;
  }
  while (g < glob.size() && glob[g] == '*')
    ++g;
  return g == glob.size();
}

bool NameFilter::parse(std::string_view globs, std::string &error) {
  globs_.clear();
  while (!globs.empty()) {
    size_t comma = globs.find(',');
    std::string_view piece = globs.substr(0, comma);
    if (!piece.empty())
      globs_.emplace_back(piece);
    globs = comma == std::string_view::npos ? std::string_view() : globs.substr(comma + 1);
  }
  if (globs_.empty()) {
    error = "--filter needs at least one glob (for example --filter='L_*,*.rotateX')";
    return false;
  }
  return true;
}

bool NameFilter::matches(std::string_view name) const {
  if (globs_.empty())
    return true;
  for (const std::string &g : globs_)
    if (globMatches(g, name))
      return true;
  return false;
}

bool NameFilter::matchesAny(std::string_view name,
                            const std::vector<std::string_view> &plugs) const {
  if (matches(name))
    return true;
  for (std::string_view plug : plugs)
    if (matches(plug))
      return true;
  return false;
}

} // namespace rigc
