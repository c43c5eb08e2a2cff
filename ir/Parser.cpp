//===- Parser.cpp - read the textual IR --------------------------------------===//
//
// A hand-written lexer and recursive-descent parser for the form
// ir/Printer.cpp writes (grammar in docs/ir.md). The whole buffer is lexed
// first so the parser can look two tokens ahead: `%a = ...` starts a new
// instruction, which lets operand lists end without a line break mattering.
//
// Value names are local to a function, defined once and before any use, and
// renumbered by position (the k-th instruction is %k whatever it was called).
// Everything the parser can check with a source position it checks here
// (arity, input index bounds, declared outputs, unique names) so errors carry
// a caret; the verifier re-checks the rest. After a syntax error the parser
// skips to the next statement or function and keeps going, so one run reports
// every independent error. It never reads out of bounds on any bytes: every
// loop consumes a token or stops at end of input.
//
//===----------------------------------------------------------------------===//
#include "ir/Parser.h"

#include "ir/Interpreter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <unordered_map>

namespace rigc::ir {
namespace {

enum class Tok { Eof, Ident, Global, Value, String, Number, LParen, RParen, LBrace, RBrace, Comma,
                 Equal, Arrow };

struct Token {
  Tok kind = Tok::Eof;
  std::string text; ///< Ident/Number: as written; Global/Value: the name; String: decoded
  SourceLoc loc;
  bool bad = false;    ///< malformed and already diagnosed: users fail quietly
  unsigned length = 1; ///< columns, for the caret underline
};

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool isNameChar(char c) { return isIdentChar(c) || c == '.'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// Collects diagnostics so lexer and parser errors come out in source order
/// (the lexer runs over the whole buffer before the parser starts).
class Reporter {
public:
  /// `limit`: the engine's error limit (0: none).
  explicit Reporter(unsigned limit) : limit_(limit) {}
  /// One error more than the engine prints (so that it prints its "too many
  /// errors" line): the lexer and the parser stop here. Both report in
  /// source order, so the first errors of the merged list are among the
  /// first of each.
  bool full() const { return limit_ != 0 && groups_.size() > limit_; }

  void error(SourceLoc loc, std::string message, unsigned length = 1) {
    groups_.push_back({{loc, Severity::Error, std::move(message), length}});
  }
  /// Attaches a note to the last error.
  void note(SourceLoc loc, std::string message) {
    if (!groups_.empty())
      groups_.back().push_back({loc, Severity::Note, std::move(message), 1});
  }
  void flush(DiagnosticEngine &diag) {
    std::stable_sort(groups_.begin(), groups_.end(), [](const Group &a, const Group &b) {
      const SourceLoc &x = a.front().loc, &y = b.front().loc;
      return x.line != y.line ? x.line < y.line : x.column < y.column;
    });
    // The engine's error limit (-ferror-limit) ends the listing: random
    // bytes would otherwise give one error per byte.
    for (const Group &group : groups_) {
      if (diag.stopped())
        break;
      for (const Entry &e : group)
        if (e.severity == Severity::Note)
          diag.note(e.loc, e.message, e.length);
        else
          diag.error(e.loc, e.message, e.length);
    }
    groups_.clear();
  }

private:
  struct Entry {
    SourceLoc loc;
    Severity severity;
    std::string message;
    unsigned length;
  };
  using Group = std::vector<Entry>;
  std::vector<Group> groups_;
  unsigned limit_;
};

std::string describeChar(unsigned char c) {
  if (c >= 0x21 && c < 0x7f)
    return std::string("'") + static_cast<char>(c) + "'";
  static const char hex[] = "0123456789abcdef";
  return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
}

/// Splits a buffer into tokens; reports (and skips) what is not a token.
class Lexer {
public:
  Lexer(uint32_t fileId, std::string_view text, Reporter &diag)
      : fileId_(fileId), text_(text), diag_(diag) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    for (;;) {
      skipSpaceAndComments();
      if (pos_ >= text_.size() || diag_.full())
        break;
      Token t;
      if (lexOne(t))
        tokens.push_back(std::move(t));
    }
    Token eof;
    eof.kind = Tok::Eof;
    if (tokens.empty()) {
      eof.loc = {fileId_, 1, 1};
    } else {
      eof.loc = tokens.back().loc;
      eof.loc.column += tokens.back().length;
    }
    tokens.push_back(eof);
    return tokens;
  }

private:
  SourceLoc here() const {
    return {fileId_, line_, static_cast<uint32_t>(pos_ - lineStart_ + 1)};
  }
  char peek(size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  bool atEnd(size_t ahead = 0) const { return pos_ + ahead >= text_.size(); }

  /// Advances over one byte, counting "\n", "\r\n" and a lone "\r" as line ends
  /// exactly as SourceManager does.
  void advance() {
    char c = text_[pos_++];
    if (c == '\n' || (c == '\r' && peek() != '\n')) {
      ++line_;
      lineStart_ = pos_;
    }
  }

  void skipSpaceAndComments() {
    while (!atEnd()) {
      char c = peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        advance();
      } else if (c == ';') {
        while (!atEnd() && peek() != '\n' && peek() != '\r')
          advance();
      } else {
        break;
      }
    }
  }

  void finish(Token &t, Tok kind, size_t start) {
    t.kind = kind;
    t.length = static_cast<unsigned>(pos_ - start);
  }

  size_t takeWhile(bool (*pred)(char)) {
    size_t start = pos_;
    while (!atEnd() && pred(peek()))
      advance();
    return pos_ - start;
  }

  /// Returns false when nothing usable was read (the error is reported).
  bool lexOne(Token &t) {
    t.loc = here();
    size_t start = pos_;
    char c = peek();
    auto single = [&](Tok kind) {
      advance();
      finish(t, kind, start);
      return true;
    };
    switch (c) {
    case '(': return single(Tok::LParen);
    case ')': return single(Tok::RParen);
    case '{': return single(Tok::LBrace);
    case '}': return single(Tok::RBrace);
    case ',': return single(Tok::Comma);
    case '=': return single(Tok::Equal);
    case '"': return lexString(t);
    case '%':
    case '@': {
      advance();
      if (c == '@' && peek() == '"') {
        if (!lexString(t))
          return false;
        t.kind = Tok::Global;
        t.length += 1; // the '@'; t.loc already points at it
        return true;
      }
      size_t n = takeWhile(isNameChar);
      if (n == 0) {
        diag_.error(t.loc, std::string("expected a name after '") + c + "'");
        return false;
      }
      t.text = std::string(text_.substr(start + 1, n));
      finish(t, c == '%' ? Tok::Value : Tok::Global, start);
      return true;
    }
    default: break;
    }
    if (c == '-' && peek(1) == '>') {
      advance();
      advance();
      finish(t, Tok::Arrow, start);
      return true;
    }
    if (c == '-' || c == '+' || isDigit(c) || (c == '.' && isDigit(peek(1))))
      return lexNumber(t);
    if (isIdentStart(c)) {
      takeWhile(isIdentChar);
      t.text = std::string(text_.substr(start, pos_ - start));
      finish(t, Tok::Ident, start);
      return true;
    }
    diag_.error(t.loc, "unexpected character " + describeChar(static_cast<unsigned char>(c)));
    advance();
    return false;
  }

  /// number ::= ['-'|'+'] (digits ['.' [digits]] | '.' digits) [('e'|'E') ['-'|'+'] digits]
  ///          | ['-'|'+'] ('inf' | 'nan')
  bool lexNumber(Token &t) {
    size_t start = pos_;
    if (peek() == '-' || peek() == '+')
      advance();
    bool ok;
    if (isIdentStart(peek())) {
      size_t wordStart = pos_;
      takeWhile(isIdentChar);
      std::string_view word = text_.substr(wordStart, pos_ - wordStart);
      ok = word == "inf" || word == "nan";
    } else {
      size_t digits = takeWhile(isDigit);
      if (peek() == '.') {
        advance();
        digits += takeWhile(isDigit);
      }
      ok = digits > 0;
      if (ok && (peek() == 'e' || peek() == 'E') &&
          (isDigit(peek(1)) || ((peek(1) == '-' || peek(1) == '+') && isDigit(peek(2))))) {
        advance();
        if (peek() == '-' || peek() == '+')
          advance();
        takeWhile(isDigit);
      }
    }
    // "12abc" or "1.2.3" is one bad number, not a number and a name.
    if (!atEnd() && isNameChar(peek())) {
      takeWhile(isNameChar);
      ok = false;
    }
    t.text = std::string(text_.substr(start, pos_ - start));
    finish(t, Tok::Number, start);
    if (!ok) {
      diag_.error(t.loc, "invalid number '" + t.text + "'", t.length);
      t.bad = true;
    }
    return true;
  }

  /// string ::= '"' {char | '\"' | '\\' | '\n' | '\t' | '\r' | '\x' hex hex} '"'
  bool lexString(Token &t) {
    size_t start = pos_;
    SourceLoc open = here();
    advance(); // the opening quote
    std::string value;
    bool ok = true;
    for (;;) {
      if (atEnd() || peek() == '\n' || peek() == '\r') {
        diag_.error(open, "unterminated string");
        t.bad = true;
        break;
      }
      char c = peek();
      if (c == '"') {
        advance();
        break;
      }
      if (c != '\\') {
        value += c;
        advance();
        continue;
      }
      SourceLoc escapeLoc = here();
      advance();
      char e = peek();
      auto hexValue = [](char h) {
        if (isDigit(h)) return h - '0';
        if (h >= 'a' && h <= 'f') return h - 'a' + 10;
        if (h >= 'A' && h <= 'F') return h - 'A' + 10;
        return -1;
      };
      if (e == '"' || e == '\\') {
        value += e;
        advance();
      } else if (e == 'n' || e == 't' || e == 'r') {
        value += e == 'n' ? '\n' : e == 't' ? '\t' : '\r';
        advance();
      } else if (e == 'x' && hexValue(peek(1)) >= 0 && hexValue(peek(2)) >= 0) {
        value += static_cast<char>(hexValue(peek(1)) * 16 + hexValue(peek(2)));
        advance();
        advance();
        advance();
      } else {
        diag_.error(escapeLoc, "unknown escape sequence in string");
        ok = false; // keep reading to the closing quote
      }
    }
    t.text = std::move(value);
    finish(t, Tok::String, start);
    t.bad = t.bad || !ok;
    return true;
  }

  uint32_t fileId_;
  std::string_view text_;
  Reporter &diag_;
  size_t pos_ = 0;
  size_t lineStart_ = 0;
  uint32_t line_ = 1;
};

std::string plural(size_t n, const char *word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

class Parser {
public:
  Parser(std::vector<Token> tokens, Reporter &diag, Module &out)
      : toks_(std::move(tokens)), diag_(diag), out_(out) {}

  /// module ::= {function}
  void parseModule() {
    while (peek().kind != Tok::Eof && !diag_.full()) {
      if (isKeyword(peek(), "expr")) {
        parseFunction();
      } else {
        error(peek(), "expected 'expr' to start a function");
        skipToNextFunction();
      }
    }
  }

private:
  const Token &peek(size_t ahead = 0) const {
    size_t i = pos_ + ahead;
    return i < toks_.size() ? toks_[i] : toks_.back();
  }
  const Token &take() {
    const Token &t = peek();
    if (pos_ + 1 < toks_.size())
      ++pos_;
    return t;
  }
  static bool isKeyword(const Token &t, const char *word) {
    return t.kind == Tok::Ident && t.text == word;
  }
  /// Reports a syntax error at `t`, unless it follows a malformed token whose
  /// error already explains it (an unterminated string swallows the rest of
  /// its line, so "expected ')'" would only be noise).
  void error(const Token &t, const std::string &message) {
    if (pos_ > 0 && toks_[pos_ - 1].bad && &t == &peek())
      return;
    diag_.error(t.loc, message, t.length);
  }

  static const char *spell(Tok k) {
    switch (k) {
    case Tok::Eof: return "end of file";
    case Tok::Ident: return "a name";
    case Tok::Global: return "a function name ('@name')";
    case Tok::Value: return "a value ('%name')";
    case Tok::String: return "a string";
    case Tok::Number: return "a number";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::Comma: return "','";
    case Tok::Equal: return "'='";
    case Tok::Arrow: return "'->'";
    }
    return "a token";
  }

  /// Consumes a token of `kind` or reports what was expected instead.
  bool expect(Tok kind, const char *context) {
    if (peek().kind == kind) {
      take();
      return true;
    }
    error(peek(), std::string("expected ") + spell(kind) + " " + context + ", found " +
                      describe(peek()));
    return false;
  }
  static std::string describe(const Token &t) {
    switch (t.kind) {
    case Tok::Ident: return "'" + t.text + "'";
    case Tok::Number: return "'" + t.text + "'";
    case Tok::Value: return "'%" + t.text + "'";
    case Tok::Global: return "'@" + t.text + "'";
    default: return spell(t.kind);
    }
  }

  /// After an error outside a body: skip past the next '}' (the end of the
  /// broken function) or to the next 'expr', whichever comes first.
  void skipToNextFunction() {
    while (peek().kind != Tok::Eof) {
      if (take().kind == Tok::RBrace)
        return;
      if (isKeyword(peek(), "expr"))
        return;
    }
  }

  bool atStatementStart() const {
    const Token &t = peek();
    return (t.kind == Tok::Value && peek(1).kind == Tok::Equal) || isKeyword(t, "output") ||
           t.kind == Tok::RBrace || t.kind == Tok::Eof || isKeyword(t, "expr");
  }
  /// After a syntax error inside a body: skip to the next statement.
  void skipToNextStatement() {
    if (!atStatementStart())
      take();
    while (!atStatementStart())
      take();
  }

  /// number ::= Number | 'inf' | 'nan'
  bool parseNumber(float &value, const char *context) {
    const Token &t = peek();
    bool word = t.kind == Tok::Ident && (t.text == "inf" || t.text == "nan");
    if (t.kind != Tok::Number && !word) {
      error(t, std::string("expected a number ") + context + ", found " + describe(t));
      return false;
    }
    take();
    if (t.bad)
      return false;
    std::string_view s = t.text;
    bool negative = !s.empty() && s[0] == '-';
    std::string_view unsignedText = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? s.substr(1) : s;
    if (unsignedText == "inf") {
      value = negative ? -INFINITY : INFINITY;
    } else if (unsignedText == "nan") {
      value = negative ? -NAN : NAN;
    } else {
      std::string text(s);
      value = std::strtof(text.c_str(), nullptr);
      if (std::isinf(value)) {
        error(t, "number '" + text + "' is out of float32 range");
        return false;
      }
    }
    return true;
  }

  /// integer ::= digits (no sign, no fraction)
  bool parseIndex(uint32_t &value, const char *context) {
    const Token &t = peek();
    if (t.kind != Tok::Number) {
      error(t, std::string("expected ") + context + ", found " + describe(t));
      return false;
    }
    take();
    if (t.bad)
      return false;
    uint64_t v = 0;
    for (char c : t.text) {
      if (!isDigit(c)) {
        error(t, std::string(context) + " must be a non-negative integer, got '" + t.text + "'");
        return false;
      }
      v = v * 10 + static_cast<uint64_t>(c - '0');
      if (v > 0xfffffffeu) {
        error(t, std::string(context) + " '" + t.text + "' is too large");
        return false;
      }
    }
    value = static_cast<uint32_t>(v);
    return true;
  }

  /// function ::= 'expr' function-name '(' [string {',' string}] ')'
  ///              '->' '(' [output-decl {',' output-decl}] ')' '{' {statement} '}'
  /// function-name ::= '@' name-chars | '@' string
  /// output-decl ::= string ['init' number]
  void parseFunction() {
    Function f;
    f.loc = take().loc; // 'expr'
    const Token &nameTok = peek();
    if (!expect(Tok::Global, "after 'expr'"))
      return skipToNextFunction();
    f.name = nameTok.text;
    auto [previous, fresh] = functionNames_.emplace(f.name, nameTok.loc);
    if (!fresh) {
      error(nameTok, "redefinition of function '@" + f.name + "'");
      diag_.note(previous->second, "previous definition is here");
    }
    if (!expect(Tok::LParen, "before the input plugs"))
      return skipToNextFunction();
    if (peek().kind != Tok::RParen) {
      do {
        const Token &plug = peek();
        if (!expect(Tok::String, "(an input plug)"))
          return skipToNextFunction();
        f.inputs.push_back({plug.text});
      } while (peek().kind == Tok::Comma && (take(), true));
    }
    if (!expect(Tok::RParen, "after the input plugs") || !expect(Tok::Arrow, "after the inputs") ||
        !expect(Tok::LParen, "before the output plugs"))
      return skipToNextFunction();
    if (peek().kind != Tok::RParen) {
      do {
        const Token &plug = peek();
        if (!expect(Tok::String, "(an output plug)"))
          return skipToNextFunction();
        OutputDecl out;
        out.plug = plug.text;
        if (isKeyword(peek(), "init")) {
          take();
          if (!parseNumber(out.init, "after 'init'"))
            return skipToNextFunction();
        }
        f.outputs.push_back(out);
      } while (peek().kind == Tok::Comma && (take(), true));
    }
    if (!expect(Tok::RParen, "after the output plugs") ||
        !expect(Tok::LBrace, "to open the function body"))
      return skipToNextFunction();
    parseBody(f);
    out_.functions.push_back(std::move(f));
  }

  /// statement ::= instruction | output
  void parseBody(Function &f) {
    values_.clear();
    outputLocs_.assign(f.outputs.size(), SourceLoc{});
    for (;;) {
      const Token &t = peek();
      if (t.kind == Tok::RBrace) {
        take();
        return;
      }
      if (t.kind == Tok::Eof || isKeyword(t, "expr")) {
        error(t, "expected '}' to close function '@" + f.name + "', found " + describe(t));
        return;
      }
      if (t.kind == Tok::Value)
        parseInstruction(f);
      else if (isKeyword(t, "output"))
        parseOutput(f);
      else {
        error(t, "expected an instruction, 'output' or '}', found " + describe(t));
        skipToNextStatement();
      }
    }
  }

  /// Resolves a use of `%name`; reports it when undefined.
  ValueId use(const Token &t) {
    auto it = values_.find(t.text);
    if (it == values_.end()) {
      error(t, "use of undefined value '%" + t.text + "'");
      return kNoValue;
    }
    return it->second.id;
  }

  /// instruction ::= value '=' mnemonic operands
  /// operands    ::= number                  (const)
  ///               | integer                 (input)
  ///               | value table             (a table op: curve)
  ///               | [value {',' value}]     (every other op)
  void parseInstruction(Function &f) {
    const Token &nameTok = take();
    Instr in;
    in.loc = nameTok.loc;
    bool ok = expect(Tok::Equal, "after the value name");
    const Token &opTok = peek();
    if (ok && opTok.kind != Tok::Ident) {
      error(opTok, "expected an operation name, found " + describe(opTok));
      ok = false;
    }
    if (ok) {
      take();
      if (!lookupOp(opTok.text, in.op)) {
        error(opTok, "unknown operation '" + opTok.text + "'" + suggestOp(opTok.text));
        ok = false;
      }
    }
    if (ok && in.op == Op::Const) {
      ok = parseNumber(in.imm, "after 'const'");
    } else if (ok && in.op == Op::Input) {
      ok = parseIndex(in.index, "an input index");
      if (ok && in.index >= f.inputs.size()) {
        error(toks_[pos_ - 1], "input index " + std::to_string(in.index) + " is out of range: '@" +
                                   f.name + "' declares " + plural(f.inputs.size(), "input"));
      }
    } else if (ok && hasTable(in.op)) {
      ok = parseOperands(in.operands);
      if (ok && in.operands.size() != arity(in.op)) {
        error(opTok, "'" + opTok.text + "' takes " + plural(arity(in.op), "operand") + ", got " +
                         std::to_string(in.operands.size()));
        ok = false;
      }
      std::vector<float> table;
      const Token &open = peek();
      ok = ok && parseTable(table);
      std::string why;
      if (ok && !checkOpTable(in.op, table, why)) {
        error(open, "bad table for '" + opTok.text + "': " + why);
        ok = false;
      }
      if (ok) {
        in.index = static_cast<uint32_t>(f.tables.size());
        f.tables.push_back(std::move(table));
      }
    } else if (ok) {
      ok = parseOperands(in.operands);
      if (ok && in.operands.size() != arity(in.op))
        error(opTok, "'" + opTok.text + "' takes " + plural(arity(in.op), "operand") + ", got " +
                         std::to_string(in.operands.size()));
    }
    if (!ok) {
      skipToNextStatement();
      in = Instr{}; // a placeholder keeps later numbering and uses intact
      in.loc = nameTok.loc;
    }
    // Defined after its operands are read: `%1 = neg %1` is a use before definition.
    ValueId id = static_cast<ValueId>(f.body.size());
    f.body.push_back(std::move(in));
    auto [it, fresh] = values_.emplace(nameTok.text, Defined{id, nameTok.loc});
    if (!fresh) {
      error(nameTok, "redefinition of value '%" + nameTok.text + "'");
      diag_.note(it->second.loc, "previous definition is here");
    }
  }

  /// table ::= '(' number {',' number} ')'
  bool parseTable(std::vector<float> &table) {
    if (!expect(Tok::LParen, "to open the table"))
      return false;
    for (;;) {
      float v;
      if (!parseNumber(v, "in the table"))
        return false;
      table.push_back(v);
      if (peek().kind == Tok::RParen) {
        take();
        return true;
      }
      if (!expect(Tok::Comma, "or ')' in the table"))
        return false;
    }
  }

  /// Reads `[value {',' value}]`; an operand list never swallows the name of
  /// the next instruction (`%v` followed by '=').
  bool parseOperands(ir::Operands &operands) {
    auto startsInstruction = [&] { return peek().kind == Tok::Value && peek(1).kind == Tok::Equal; };
    if (peek().kind != Tok::Value || startsInstruction())
      return true;
    operands.push_back(use(take()));
    while (peek().kind == Tok::Comma) {
      take();
      if (peek().kind != Tok::Value || startsInstruction()) {
        error(peek(), "expected a value after ',', found " + describe(peek()));
        return false;
      }
      operands.push_back(use(take()));
    }
    return true;
  }

  /// output ::= 'output' integer ',' value
  void parseOutput(Function &f) {
    take(); // 'output'
    const Token &indexTok = peek();
    uint32_t k = 0;
    if (!parseIndex(k, "an output index") || !expect(Tok::Comma, "after the output index") ||
        !expect(Tok::Value, "(the output's value)")) {
      skipToNextStatement();
      return;
    }
    ValueId v = use(toks_[pos_ - 1]);
    if (k >= f.outputs.size()) {
      error(indexTok, "output " + std::to_string(k) + " is not declared ('@" + f.name +
                          "' has " + plural(f.outputs.size(), "output") + ")");
      return;
    }
    if (outputLocs_[k].valid()) {
      error(indexTok, "output " + std::to_string(k) + " is assigned twice");
      diag_.note(outputLocs_[k], "previous assignment is here");
      return;
    }
    outputLocs_[k] = indexTok.loc;
    f.outputs[k].value = v;
  }

  static std::string suggestOp(const std::string &name) {
    const char *best = nullptr;
    unsigned bestDistance = ~0u;
    for (unsigned i = 0; i < kNumOps; ++i) {
      const char *candidate = opInfo(static_cast<Op>(i)).mnemonic;
      unsigned d = editDistance(name, candidate);
      if (d < bestDistance) {
        bestDistance = d;
        best = candidate;
      }
    }
    unsigned allowed = std::max<unsigned>(1, static_cast<unsigned>(name.size()) / 3);
    if (best && bestDistance <= allowed)
      return std::string("; did you mean '") + best + "'?";
    return "";
  }

  struct Defined {
    ValueId id;
    SourceLoc loc;
  };

  std::vector<Token> toks_;
  size_t pos_ = 0;
  Reporter &diag_;
  Module &out_;
  std::map<std::string, SourceLoc> functionNames_;
  std::unordered_map<std::string, Defined> values_;
  std::vector<SourceLoc> outputLocs_;
};

} // namespace

bool parseModule(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag, Module &out) {
  unsigned errorsBefore = diag.errorCount();
  Reporter reporter(diag.errorLimit());
  Lexer lexer(fileId, sm.text(fileId), reporter);
  Parser parser(lexer.run(), reporter, out);
  parser.parseModule();
  reporter.flush(diag);
  return diag.errorCount() == errorsBefore;
}

bool parseModuleText(const std::string &text, Module &out, std::string &diagnostics,
                     const std::string &bufferName) {
  SourceManager sm;
  uint32_t id = sm.addBuffer(bufferName, text);
  std::ostringstream os;
  DiagnosticEngine diag(sm, os);
  bool ok = parseModule(id, sm, diag, out);
  diagnostics = os.str();
  return ok;
}

} // namespace rigc::ir
