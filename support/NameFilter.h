//===- NameFilter.h - --filter=GLOB: which expressions a dump shows --------===//
//
// `--filter=GLOB[,GLOB...]` narrows the dumps and `--emit=ir|ast|dot` to the
// expressions whose name or an output plug matches one of the globs, like
// opt's -filter-print-funcs. A glob is matched against the whole name:
//
//   *        any run of characters, the empty one included
//   ?        one character
//   [abc]    one of a, b, c;  [a-z] a range;  [!a] or [^a] anything but a
//
// Any other character matches itself; `\` makes the next one literal. No
// globs (an empty filter) matches everything.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rigc {

/// Does `glob` match the whole of `text`? A '[' with no closing ']' matches
/// itself. Time O(|glob| * |text|) at worst.
bool globMatches(std::string_view glob, std::string_view text);

class NameFilter {
public:
  /// Globs separated by commas; empty pieces are ignored. False, with
  /// `error` set, when no glob is left.
  bool parse(std::string_view globs, std::string &error);

  /// No glob given: every name passes.
  bool empty() const { return globs_.empty(); }
  bool matches(std::string_view name) const;
  /// `name` or any of `plugs` matches.
  bool matchesAny(std::string_view name, const std::vector<std::string_view> &plugs) const;

  const std::vector<std::string> &globs() const { return globs_; }

private:
  std::vector<std::string> globs_;
};

} // namespace rigc
