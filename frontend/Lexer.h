//===- Lexer.h - tokens of the Maya expression language ----------------------===//
//
// Splits expression text into tokens, each with the file, line and column of
// its first character. The text may be a whole buffer (Expression Editor files,
// internal text) or text decoded out of another file (an XML attribute with its
// entities replaced): a TextSource then carries, for each byte of the decoded
// text, the byte offset it came from in the registered buffer, so every token
// (and every diagnostic) points into the file the user can open.
//
// The lexer recognises more than the runtime accepts (strings, backticks,
// every MEL keyword) so that the parser can reject those constructs by name
// instead of reporting a confusing syntax error. It
// reports malformed tokens (unterminated comments or strings, bad numbers,
// stray characters) itself and keeps going.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "support/Diagnostics.h"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rigc::frontend {

enum class TokenKind {
  EndOfFile,
  Number,      ///< 3  2.5  .5  1e-3  2.
  InputRef,    ///< .I[n]
  OutputRef,   ///< .O[n]
  Plug,        ///< Node.attr  Node.attr[3]  ns:node.attr  |grp|ctrl.attr
  Local,       ///< $name, and `$v.x` (a vector component: one token)
  Identifier,  ///< function names and other bare words
  String,      ///< "..." (rejected by the parser)
  Backtick,    ///< ` (MEL command substitution, rejected)
  // MEL keywords, KwIf..KwContinue (the parser's "keyword cannot be used as
  // a value" range). proc, global, string, matrix, return and continue are
  // rejected by name; the others are statements, types and casts rigc reads.
  KwIf, KwElse, KwFloat, KwInt,
  KwFor, KwWhile, KwDo, KwSwitch, KwCase, KwDefault, KwProc, KwGlobal, KwString,
  KwVector, KwMatrix, KwReturn, KwBreak, KwContinue, KwTime, KwFrame,
  // Punctuation and operators.
  LParen, RParen, LBrace, RBrace, LBracket, RBracket, Comma, Semicolon,
  Question, Colon, Assign, PlusAssign, MinusAssign, StarAssign, SlashAssign,
  Plus, Minus, Star, Slash, Percent, Caret, Not, Less, LessEqual, Greater,
  GreaterEqual, EqualEqual, NotEqual, AndAnd, OrOr, PlusPlus, MinusMinus,
  VectorOpen,  ///< <<
  VectorClose, ///< >>
};

/// A short human name for diagnostics: "'+'", "number", "end of input".
std::string describe(TokenKind kind);

/// A token's text is a view into the decoded text it was read from (the
/// TextSource's), so tokens are copied without allocating; that text
/// outlives every token the parser holds.
struct Token {
  TokenKind kind = TokenKind::EndOfFile;
  std::string_view text; ///< the decoded spelling
  SourceLoc loc;         ///< first character, in the registered buffer
  unsigned length = 1;   ///< columns the token covers in that buffer (for '~')
  double number = 0;     ///< Number
  bool isInt = false;    ///< Number written without '.' or exponent
  unsigned index = 0;    ///< InputRef / OutputRef
};

/// Where expression text lives. With `rawOffsets` empty, byte i of `text` is
/// byte `baseOffset + i` of buffer `fileId`; otherwise it is `rawOffsets[i]`
/// (which then has text.size() + 1 entries, the last one for the end).
struct TextSource {
  uint32_t fileId = 0;
  std::string_view text;
  size_t baseOffset = 0;
  std::vector<size_t> rawOffsets;

  size_t rawOffset(size_t i) const {
    if (rawOffsets.empty())
      return baseOffset + i;
    return rawOffsets[i < rawOffsets.size() ? i : rawOffsets.size() - 1];
  }
};

/// Largest .I[n] / .O[n] index accepted (keeps tables small on bad input).
constexpr unsigned kMaxPlugIndex = 4095;

/// Hands out the tokens of a text one at a time, diagnosing malformed ones as
/// it meets them. The parser keeps only the token it is at and one of
/// lookahead, so a whole file's tokens are never held at once (they took 36
/// bytes of memory per input byte). `src` must outlive the lexer.
class Lexer {
public:
  Lexer(const TextSource &src, const SourceManager &sm, DiagnosticEngine &diag);
  ~Lexer();
  Lexer(const Lexer &) = delete;
  Lexer &operator=(const Lexer &) = delete;
  /// The next token; EndOfFile at the end of the text, and on every call after.
  Token next();

private:
  class Scanner;
  std::unique_ptr<Scanner> scanner_;
};

/// Tokenizes the whole text (for tests); the result ends with one EndOfFile token.
std::vector<Token> tokenize(const TextSource &src, const SourceManager &sm,
                            DiagnosticEngine &diag);

} // namespace rigc::frontend
