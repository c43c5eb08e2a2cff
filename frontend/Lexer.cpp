//===- Lexer.cpp - tokens of the Maya expression language --------------------===//
//
// A hand-written scanner over the decoded text. Operators are matched longest
// first, except that `*-` is two tokens (`a*-b` is common in rigs) and `- -x`
// is two minus signs. `.I[n]` / `.O[n]` are single tokens, and so is a whole
// plug name with its namespace, DAG path and index (`|grp|ns:ctrl.attr[2]`),
// because the parser never has to look inside one.
//
//===----------------------------------------------------------------------===//
#include "frontend/Lexer.h"

#include "support/Float32.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

namespace rigc::frontend {

std::string describe(TokenKind kind) {
  switch (kind) {
  case TokenKind::EndOfFile: return "end of input";
  case TokenKind::Number: return "number";
  case TokenKind::InputRef: return "input '.I[n]'";
  case TokenKind::OutputRef: return "output '.O[n]'";
  case TokenKind::Plug: return "plug name";
  case TokenKind::Local: return "local variable";
  case TokenKind::Identifier: return "identifier";
  case TokenKind::String: return "string";
  case TokenKind::Backtick: return "'`'";
  case TokenKind::KwIf: return "'if'";
  case TokenKind::KwElse: return "'else'";
  case TokenKind::KwFloat: return "'float'";
  case TokenKind::KwInt: return "'int'";
  case TokenKind::KwFor: return "'for'";
  case TokenKind::KwWhile: return "'while'";
  case TokenKind::KwDo: return "'do'";
  case TokenKind::KwSwitch: return "'switch'";
  case TokenKind::KwCase: return "'case'";
  case TokenKind::KwDefault: return "'default'";
  case TokenKind::KwProc: return "'proc'";
  case TokenKind::KwGlobal: return "'global'";
  case TokenKind::KwString: return "'string'";
  case TokenKind::KwVector: return "'vector'";
  case TokenKind::KwMatrix: return "'matrix'";
  case TokenKind::KwReturn: return "'return'";
  case TokenKind::KwBreak: return "'break'";
  case TokenKind::KwContinue: return "'continue'";
  case TokenKind::KwTime: return "'time'";
  case TokenKind::KwFrame: return "'frame'";
  case TokenKind::LParen: return "'('";
  case TokenKind::RParen: return "')'";
  case TokenKind::LBrace: return "'{'";
  case TokenKind::RBrace: return "'}'";
  case TokenKind::LBracket: return "'['";
  case TokenKind::RBracket: return "']'";
  case TokenKind::Comma: return "','";
  case TokenKind::Semicolon: return "';'";
  case TokenKind::Question: return "'?'";
  case TokenKind::Colon: return "':'";
  case TokenKind::Assign: return "'='";
  case TokenKind::PlusAssign: return "'+='";
  case TokenKind::MinusAssign: return "'-='";
  case TokenKind::StarAssign: return "'*='";
  case TokenKind::SlashAssign: return "'/='";
  case TokenKind::Plus: return "'+'";
  case TokenKind::Minus: return "'-'";
  case TokenKind::Star: return "'*'";
  case TokenKind::Slash: return "'/'";
  case TokenKind::Percent: return "'%'";
  case TokenKind::Caret: return "'^'";
  case TokenKind::Not: return "'!'";
  case TokenKind::Less: return "'<'";
  case TokenKind::LessEqual: return "'<='";
  case TokenKind::Greater: return "'>'";
  case TokenKind::GreaterEqual: return "'>='";
  case TokenKind::EqualEqual: return "'=='";
  case TokenKind::NotEqual: return "'!='";
  case TokenKind::AndAnd: return "'&&'";
  case TokenKind::OrOr: return "'||'";
  case TokenKind::PlusPlus: return "'++'";
  case TokenKind::MinusMinus: return "'--'";
  case TokenKind::VectorOpen: return "'<<'";
  case TokenKind::VectorClose: return "'>>'";
  }
  return "token";
}

namespace {

struct Keyword {
  std::string_view spelling; // a view, so matching needs no strlen
  TokenKind kind;
};
const Keyword kKeywords[] = {
    {"if", TokenKind::KwIf},         {"else", TokenKind::KwElse},
    {"float", TokenKind::KwFloat},   {"int", TokenKind::KwInt},
    {"for", TokenKind::KwFor},       {"while", TokenKind::KwWhile},
    {"do", TokenKind::KwDo},         {"switch", TokenKind::KwSwitch},
    {"case", TokenKind::KwCase},     {"default", TokenKind::KwDefault},
    {"proc", TokenKind::KwProc},     {"global", TokenKind::KwGlobal},
    {"string", TokenKind::KwString}, {"vector", TokenKind::KwVector},
    {"matrix", TokenKind::KwMatrix}, {"return", TokenKind::KwReturn},
    {"break", TokenKind::KwBreak},   {"continue", TokenKind::KwContinue},
    {"time", TokenKind::KwTime},     {"frame", TokenKind::KwFrame},
};

/// Operators, longest spelling first so that `<=` wins over `<`. `*-` is
/// deliberately absent: it is `*` followed by unary `-`.
const Keyword kOperators[] = {
    {"<<", TokenKind::VectorOpen}, {">>", TokenKind::VectorClose},
    {"<=", TokenKind::LessEqual},  {">=", TokenKind::GreaterEqual},
    {"==", TokenKind::EqualEqual}, {"!=", TokenKind::NotEqual},
    {"&&", TokenKind::AndAnd},     {"||", TokenKind::OrOr},
    {"++", TokenKind::PlusPlus},   {"--", TokenKind::MinusMinus},
    {"+=", TokenKind::PlusAssign}, {"-=", TokenKind::MinusAssign},
    {"*=", TokenKind::StarAssign}, {"/=", TokenKind::SlashAssign},
    {"(", TokenKind::LParen},      {")", TokenKind::RParen},
    {"{", TokenKind::LBrace},      {"}", TokenKind::RBrace},
    {"[", TokenKind::LBracket},    {"]", TokenKind::RBracket},
    {",", TokenKind::Comma},       {";", TokenKind::Semicolon},
    {"?", TokenKind::Question},    {":", TokenKind::Colon},
    {"=", TokenKind::Assign},      {"+", TokenKind::Plus},
    {"-", TokenKind::Minus},       {"*", TokenKind::Star},
    {"/", TokenKind::Slash},       {"%", TokenKind::Percent},
    {"^", TokenKind::Caret},       {"!", TokenKind::Not},
    {"<", TokenKind::Less},        {">", TokenKind::Greater},
};

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// strtod of a token's spelling, which is not NUL-terminated: copied to a
/// buffer on the stack (a number token is short; a longer one to the heap).
double parseDouble(std::string_view spelling) {
  char buffer[64];
  if (spelling.size() < sizeof buffer) {
    spelling.copy(buffer, spelling.size());
    buffer[spelling.size()] = '\0';
    return std::strtod(buffer, nullptr);
  }
  return std::strtod(std::string(spelling).c_str(), nullptr);
}

} // namespace

class Lexer::Scanner {
public:
  Scanner(const TextSource &src, const SourceManager &sm, DiagnosticEngine &diag)
      : src_(src), text_(src.text), sm_(sm), diag_(diag) {
    // A UTF-8 byte order mark is not part of the expression.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF")
      pos_ = 3;
  }

  /// The next token; EndOfFile at the end, and again on every later call.
  Token next() {
    for (;;) {
      skipSpaceAndComments();
      // Past the error limit nothing more is printed: stop reading.
      if (pos_ >= text_.size() || diag_.stopped()) {
        Token eof;
        eof.kind = TokenKind::EndOfFile;
        eof.loc = locAt(text_.size());
        return eof;
      }
      Token t;
      if (scanToken(t))
        return t;
    }
  }

private:
  const TextSource &src_;
  std::string_view text_;
  const SourceManager &sm_;
  DiagnosticEngine &diag_;
  size_t pos_ = 0;
  mutable SourceManager::LineHint lineHint_; ///< tokens come in file order

  char peek(size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  SourceLoc locAt(size_t i) const {
    return sm_.locForOffset(src_.fileId, src_.rawOffset(i), lineHint_);
  }
  unsigned rawLength(size_t begin, size_t end) const {
    size_t a = src_.rawOffset(begin), b = src_.rawOffset(end);
    return b > a ? static_cast<unsigned>(b - a) : 1;
  }
  void error(size_t begin, size_t end, const std::string &message) {
    diag_.error(locAt(begin), message, rawLength(begin, end));
  }

  void skipSpaceAndComments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        ++pos_;
      } else if (c == '/' && peek(1) == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r')
          ++pos_;
      } else if (c == '/' && peek(1) == '*') {
        size_t start = pos_;
        size_t end = text_.find("*/", pos_ + 2);
        if (end == std::string_view::npos) {
          error(start, start + 2, "unterminated '/*' comment");
          pos_ = text_.size();
        } else {
          pos_ = end + 2;
        }
      } else {
        return;
      }
    }
  }

  Token make(TokenKind kind, size_t begin) const {
    Token t;
    t.kind = kind;
    t.text = text_.substr(begin, pos_ - begin);
    t.loc = locAt(begin);
    t.length = rawLength(begin, pos_);
    return t;
  }

  /// Returns false when the characters were diagnosed and dropped.
  bool scanToken(Token &t) {
    size_t begin = pos_;
    char c = peek();
    if (isDigit(c) || (c == '.' && isDigit(peek(1))))
      return scanNumber(t);
    if (c == '.' && (peek(1) == 'I' || peek(1) == 'O') && !isIdentChar(peek(2)))
      return scanPlugIndex(t);
    if (c == '$')
      return scanLocal(t);
    if (isIdentStart(c) || (c == '|' && isIdentStart(peek(1))))
      return scanWord(t);
    if (c == '"')
      return scanString(t);
    if (c == '`') {
      ++pos_;
      t = make(TokenKind::Backtick, begin);
      return true;
    }
    // Every operator is one or two characters (peek past the end is '\0').
    for (const Keyword &op : kOperators) {
      if (op.spelling[0] == c && (op.spelling.size() == 1 || peek(1) == op.spelling[1])) {
        pos_ += op.spelling.size();
        t = make(op.kind, begin);
        return true;
      }
    }
    // Anything else: one character, or one whole UTF-8 sequence.
    ++pos_;
    if (static_cast<unsigned char>(c) >= 0x80) {
      while (pos_ < text_.size() && (static_cast<unsigned char>(text_[pos_]) & 0xC0) == 0x80)
        ++pos_;
      error(begin, pos_, "unexpected non-ASCII character '" +
                             std::string(text_.substr(begin, pos_ - begin)) + "'");
    } else if (std::isprint(static_cast<unsigned char>(c))) {
      error(begin, pos_, std::string("unexpected character '") + c + "'");
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(c));
      error(begin, pos_, std::string("unexpected control character ") + hex);
    }
    return false;
  }

  /// number ::= digits ('.' digits?)? exponent? | '.' digits exponent?
  /// exponent ::= [eE] [+-]? digits
  bool scanNumber(Token &t) {
    size_t begin = pos_;
    bool isInt = true;
    while (isDigit(peek()))
      ++pos_;
    if (peek() == '.') {
      isInt = false;
      ++pos_;
      while (isDigit(peek()))
        ++pos_;
    }
    if (peek() == 'e' || peek() == 'E') {
      size_t expStart = pos_;
      size_t digitsAt = pos_ + 1;
      if (digitsAt < text_.size() && (text_[digitsAt] == '+' || text_[digitsAt] == '-'))
        ++digitsAt;
      if (digitsAt < text_.size() && isDigit(text_[digitsAt])) {
        isInt = false;
        pos_ = digitsAt;
        while (isDigit(peek()))
          ++pos_;
      } else {
        pos_ = expStart + 1;
        while (isIdentChar(peek()))
          ++pos_;
        error(begin, pos_, "malformed number '" + std::string(text_.substr(begin, pos_ - begin)) +
                               "': exponent has no digits");
        return false;
      }
    }
    if (isIdentStart(peek())) {
      while (isIdentChar(peek()))
        ++pos_;
      error(begin, pos_, "malformed number '" + std::string(text_.substr(begin, pos_ - begin)) + "'");
      return false;
    }
    t = make(TokenKind::Number, begin);
    t.number = parseDouble(t.text);
    t.isInt = isInt;
    checkFloat32Range(t, begin);
    return true;
  }

  /// The runtime holds every number in float32: a literal past its range
  /// would silently become infinity (an error), one too small for its
  /// smallest subnormal becomes 0 (a warning: `1e-50` meaning "tiny" is
  /// harmless, but it is not what was written). The token stays, so the
  /// parser goes on without a second error.
  void checkFloat32Range(Token &t, size_t begin) {
    if (!fitsFloat32(t.number)) {
      error(begin, pos_, "number '" + std::string(t.text) + "' is out of range: the largest float32 is "
                         "3.4028235e38");
      t.number = 0;
    } else if (t.number != 0 && static_cast<float>(t.number) == 0.0f) {
      diag_.warning(Warning::FloatUnderflow, locAt(begin), "number '" + std::string(t.text) + "' is below the smallest float32 "
                                  "(1.4e-45) and reads as 0", rawLength(begin, pos_));
    }
  }

  /// plugindex ::= '.I' '[' digits ']' | '.O' '[' digits ']'
  bool scanPlugIndex(Token &t) {
    size_t begin = pos_;
    bool isInput = peek(1) == 'I';
    pos_ += 2;
    auto skipBlanks = [&] {
      while (peek() == ' ' || peek() == '\t')
        ++pos_;
    };
    skipBlanks();
    const std::string_view what = isInput ? ".I" : ".O";
    if (peek() != '[') {
      error(begin, pos_,
            "expected '[' after '" + std::string(what) + "' (write " + std::string(what) + "[n])");
      return false;
    }
    ++pos_;
    skipBlanks();
    size_t digitsBegin = pos_;
    while (isDigit(peek()))
      ++pos_;
    if (digitsBegin == pos_) {
      error(begin, pos_, "expected an index in '" + std::string(what) + "[...]'");
      return false;
    }
    const std::string_view digits = text_.substr(digitsBegin, pos_ - digitsBegin);
    skipBlanks();
    if (peek() != ']') {
      error(begin, pos_, "expected ']' to close '" + std::string(what) + "['");
      return false;
    }
    ++pos_;
    unsigned index = 0; // at most 6 digits are read: no overflow
    for (size_t i = 0; i < digits.size() && i < 7; ++i)
      index = index * 10 + static_cast<unsigned>(digits[i] - '0');
    if (digits.size() > 6 || index > kMaxPlugIndex) {
      error(begin, pos_, "index " + std::string(digits) + " in '" + std::string(what) +
                             "[...]' is larger than " + std::to_string(kMaxPlugIndex));
      return false;
    }
    t = make(isInput ? TokenKind::InputRef : TokenKind::OutputRef, begin);
    t.index = index;
    return true;
  }

  /// local ::= '$' [A-Za-z_] [A-Za-z0-9_]*
  bool scanLocal(Token &t) {
    size_t begin = pos_++;
    if (!isIdentStart(peek())) {
      error(begin, pos_, "expected a variable name after '$'");
      return false;
    }
    while (isIdentChar(peek()))
      ++pos_;
    // `$v.x` (a vector component) stays one token so that the parser can
    // reject it by name.
    if (peek() == '.' && isIdentStart(peek(1))) {
      ++pos_;
      while (isIdentChar(peek()))
        ++pos_;
    }
    t = make(TokenKind::Local, begin);
    return true;
  }

  /// plug ::= path ('.' ident ('[' digits ']')?)+
  /// path ::= '|'? name (('|' | ':') name)*
  /// A word with no '.' part is a keyword or an identifier.
  bool scanWord(Token &t) {
    size_t begin = pos_;
    if (peek() == '|')
      ++pos_;
    auto scanName = [&] {
      while (isIdentChar(peek()))
        ++pos_;
    };
    scanName();
    bool qualified = text_[begin] == '|';
    while ((peek() == '|' || peek() == ':') && isIdentStart(peek(1))) {
      qualified = true;
      ++pos_;
      scanName();
    }
    bool isPlug = false;
    while (peek() == '.' && isIdentStart(peek(1))) {
      isPlug = true;
      ++pos_;
      scanName();
      if (peek() == '[') {
        size_t bracket = pos_++;
        while (isDigit(peek()))
          ++pos_;
        if (peek() != ']' || pos_ == bracket + 1) {
          error(bracket, pos_, "expected '[digits]' in plug name");
          return false;
        }
        ++pos_;
      }
    }
    if (!isPlug && qualified) {
      error(begin, pos_, "'" + std::string(text_.substr(begin, pos_ - begin)) +
                             "' names a node, not a plug (write Node.attribute)");
      return false;
    }
    t = make(isPlug ? TokenKind::Plug : TokenKind::Identifier, begin);
    if (!isPlug)
      for (const Keyword &kw : kKeywords)
        if (t.text == kw.spelling)
          t.kind = kw.kind;
    return true;
  }

  /// string ::= '"' (char | '\' char)* '"'
  bool scanString(Token &t) {
    size_t begin = pos_++;
    while (pos_ < text_.size() && text_[pos_] != '"' && text_[pos_] != '\n' && text_[pos_] != '\r') {
      if (text_[pos_] == '\\' && pos_ + 1 < text_.size())
        ++pos_;
      ++pos_;
    }
    if (peek() != '"') {
      error(begin, begin + 1, "unterminated string");
      return false;
    }
    ++pos_;
    t = make(TokenKind::String, begin);
    return true;
  }
};

Lexer::Lexer(const TextSource &src, const SourceManager &sm, DiagnosticEngine &diag)
    : scanner_(std::make_unique<Scanner>(src, sm, diag)) {}
Lexer::~Lexer() = default;

Token Lexer::next() { return scanner_->next(); }

std::vector<Token> tokenize(const TextSource &src, const SourceManager &sm,
                            DiagnosticEngine &diag) {
  std::vector<Token> tokens;
  Lexer lexer(src, sm, diag);
  do
    tokens.push_back(lexer.next());
  while (tokens.back().kind != TokenKind::EndOfFile);
  return tokens;
}

} // namespace rigc::frontend
