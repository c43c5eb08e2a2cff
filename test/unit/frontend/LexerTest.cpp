//===- LexerTest.cpp - token kinds, values and line:column ------------------===//
#include "FrontendTestUtil.h"

#include <gtest/gtest.h>

using namespace rigc;
using namespace rigc::frontend;
using rigc::frontend::test::Harness;

namespace {

std::vector<Token> lex(Harness &h, const std::string &text) {
  TextSource src;
  src.fileId = h.add(text);
  src.text = h.sm.text(src.fileId);
  return tokenize(src, h.sm, h.diag);
}

std::vector<TokenKind> kinds(const std::vector<Token> &tokens) {
  std::vector<TokenKind> k;
  for (const Token &t : tokens)
    k.push_back(t.kind);
  return k;
}

using TK = TokenKind;

TEST(Lexer, AssignmentTokensWithLineAndColumn) {
  Harness h;
  auto t = lex(h, ".O[0] = 10 + .I[0]/70;");
  EXPECT_EQ(kinds(t), (std::vector<TK>{TK::OutputRef, TK::Assign, TK::Number, TK::Plus,
                                       TK::InputRef, TK::Slash, TK::Number, TK::Semicolon,
                                       TK::EndOfFile}));
  EXPECT_EQ(t[0].index, 0u);
  EXPECT_EQ(t[0].loc.line, 1u);
  EXPECT_EQ(t[0].loc.column, 1u);
  EXPECT_EQ(t[0].length, 5u); // ".O[0]"
  EXPECT_EQ(t[2].loc.column, 9u);
  EXPECT_EQ(t[4].loc.column, 14u);
  EXPECT_EQ(t[6].loc.column, 20u);
  EXPECT_EQ(h.diag.errorCount(), 0u);
}

TEST(Lexer, NumbersAndIntness) {
  Harness h;
  auto t = lex(h, "3 2.5 .5 1e-3 2. 10E2 007");
  ASSERT_EQ(t.size(), 8u);
  double values[] = {3, 2.5, 0.5, 0.001, 2, 1000, 7};
  bool ints[] = {true, false, false, false, false, false, true};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(t[i].kind, TK::Number) << i;
    EXPECT_DOUBLE_EQ(t[i].number, values[i]) << i;
    EXPECT_EQ(t[i].isInt, ints[i]) << i;
  }
}

TEST(Lexer, MalformedNumbers) {
  Harness h;
  lex(h, "1e+ 3abc");
  EXPECT_EQ(h.diag.errorCount(), 2u);
  EXPECT_NE(h.text().find("t.expr:1:1: error: malformed number '1e'"), std::string::npos) << h.text();
  EXPECT_NE(h.text().find("t.expr:1:5: error: malformed number '3abc'"), std::string::npos) << h.text();
}

TEST(Lexer, PlugNames) {
  Harness h;
  auto t = lex(h, "Node.attr Node.attr[3] ns:node.attr |grp|ctrl.attr RightShoulder.rotateY");
  ASSERT_EQ(t.size(), 6u);
  const char *texts[] = {"Node.attr", "Node.attr[3]", "ns:node.attr", "|grp|ctrl.attr",
                         "RightShoulder.rotateY"};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(t[i].kind, TK::Plug) << i;
    EXPECT_EQ(t[i].text, texts[i]);
  }
  EXPECT_EQ(t[3].loc.column, 37u);
}

TEST(Lexer, InputOutputIndices) {
  Harness h;
  auto t = lex(h, ".I[12] .O[ 3 ]");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].kind, TK::InputRef);
  EXPECT_EQ(t[0].index, 12u);
  EXPECT_EQ(t[1].kind, TK::OutputRef);
  EXPECT_EQ(t[1].index, 3u);
  lex(h, ".I[99999]");
  EXPECT_EQ(h.diag.errorCount(), 1u);
}

TEST(Lexer, LocalsAndKeywords) {
  Harness h;
  auto t = lex(h, "$x $_a1 if else float int for while do switch proc global string vector "
                  "return break continue time frame clamp");
  EXPECT_EQ(kinds(t), (std::vector<TK>{TK::Local, TK::Local, TK::KwIf, TK::KwElse, TK::KwFloat,
                                       TK::KwInt, TK::KwFor, TK::KwWhile, TK::KwDo, TK::KwSwitch,
                                       TK::KwProc, TK::KwGlobal, TK::KwString, TK::KwVector,
                                       TK::KwReturn, TK::KwBreak, TK::KwContinue, TK::KwTime,
                                       TK::KwFrame, TK::Identifier, TK::EndOfFile}));
  EXPECT_EQ(t[1].text, "$_a1");
}

TEST(Lexer, StarMinusIsTwoTokensAndDoubleNegation) {
  Harness h;
  EXPECT_EQ(kinds(lex(h, "a*-b")), (std::vector<TK>{TK::Identifier, TK::Star, TK::Minus,
                                                    TK::Identifier, TK::EndOfFile}));
  EXPECT_EQ(kinds(lex(h, "- -x")), (std::vector<TK>{TK::Minus, TK::Minus, TK::Identifier,
                                                    TK::EndOfFile}));
}

TEST(Lexer, Operators) {
  Harness h;
  EXPECT_EQ(kinds(lex(h, "<= >= == != && || ! ? : < > % , ( ) { } << >> ^")),
            (std::vector<TK>{TK::LessEqual, TK::GreaterEqual, TK::EqualEqual, TK::NotEqual,
                             TK::AndAnd, TK::OrOr, TK::Not, TK::Question, TK::Colon, TK::Less,
                             TK::Greater, TK::Percent, TK::Comma, TK::LParen, TK::RParen,
                             TK::LBrace, TK::RBrace, TK::VectorOpen, TK::VectorClose,
                             TK::Caret, TK::EndOfFile}));
}

TEST(Lexer, CommentsCrLfTabsAndBom) {
  Harness h;
  auto t = lex(h, "\xEF\xBB\xBF// first line\r\n/* block\r\n comment */\t.O[0]\r\n  = 1;");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].kind, TK::OutputRef);
  EXPECT_EQ(t[0].loc.line, 3u);
  EXPECT_EQ(t[0].loc.column, 13u); // " comment */" is 11 bytes, then a tab
  EXPECT_EQ(t[1].loc.line, 4u);
  EXPECT_EQ(t[1].loc.column, 3u);
  EXPECT_EQ(h.diag.errorCount(), 0u);
}

TEST(Lexer, UnterminatedCommentIsAnError) {
  Harness h;
  lex(h, ".O[0] = 1; /* never closed");
  EXPECT_EQ(h.diag.errorCount(), 1u);
  EXPECT_NE(h.text().find("t.expr:1:12: error: unterminated '/*' comment"), std::string::npos)
      << h.text();
}

TEST(Lexer, StringsBackticksAndStrayCharacters) {
  Harness h;
  auto t = lex(h, "\"a \\\"q\\\" b\" `ls` @");
  EXPECT_EQ(kinds(t), (std::vector<TK>{TK::String, TK::Backtick, TK::Identifier, TK::Backtick,
                                       TK::EndOfFile}));
  EXPECT_EQ(t[0].text, "\"a \\\"q\\\" b\"");
  EXPECT_EQ(h.diag.errorCount(), 1u);
  EXPECT_NE(h.text().find("unexpected character '@'"), std::string::npos);
  lex(h, "\"open");
  EXPECT_NE(h.text().find("unterminated string"), std::string::npos);
}

TEST(Lexer, MappedOffsetsPointIntoTheRawBuffer) {
  // Decoded "a<b" came from raw "x a&lt;b": offsets 2, 3 (the entity), 7.
  Harness h;
  TextSource src;
  src.fileId = h.add("x a&lt;b", "f.xml");
  std::string decoded = "a<b";
  src.text = decoded;
  src.rawOffsets = {2, 3, 7, 8};
  auto t = tokenize(src, h.sm, h.diag);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[1].kind, TK::Less);
  EXPECT_EQ(t[1].loc.column, 4u);
  EXPECT_EQ(t[1].length, 4u); // "&lt;"
  EXPECT_EQ(t[2].loc.column, 8u);
}

} // namespace
