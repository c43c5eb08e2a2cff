//===- DiagnosticsTest.cpp - named warnings, the error limit, muting --------===//
//
// Expected texts are written by hand from the format in support/Diagnostics.h.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "frontend/Lexer.h"
#include "frontend/Parser.h"
#include "support/Diagnostics.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace rigc;

namespace {

size_t count(const std::string &text, const std::string &what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

TEST(WarningTable, NamesAreUniqueAndFindable) {
  for (const WarningInfo &w : warningTable()) {
    ASSERT_EQ(findWarning(w.name), &w) << w.name;
    EXPECT_EQ(&warningInfo(w.id), &w) << w.name;
    EXPECT_GT(std::string_view(w.description).size(), 10u) << w.name;
  }
  EXPECT_EQ(findWarning("no-such-warning"), nullptr);
  EXPECT_FALSE(findWarning("division")->onByDefault);
}

TEST(Diagnostics, WarningPrintsItsNameAndObeysItsSwitches) {
  SourceManager sm;
  uint32_t f = sm.addBuffer("r.expr", "A.tx = B.ty / B.tz;\n");
  std::ostringstream os;
  DiagnosticEngine diag(sm, os);
  diag.warning(Warning::Division, SourceLoc{f, 1, 13}, "slow"); // off by default
  EXPECT_EQ(os.str(), "");
  diag.setWarningEnabled(Warning::Division, true);
  diag.warning(Warning::Division, SourceLoc{f, 1, 13}, "slow");
  EXPECT_EQ(os.str(), "r.expr:1:13: warning: slow [-Wdivision]\nA.tx = B.ty / B.tz;\n            ^\n");
  EXPECT_EQ(diag.warningCount(), 1u);
  EXPECT_EQ(diag.errorCount(), 0u);

  os.str("");
  diag.setWarningsAsErrors(true);
  diag.warning(Warning::Division, SourceLoc{}, "slow");
  EXPECT_EQ(os.str(), "rigc: error: slow [-Werror,-Wdivision]\n");
  EXPECT_EQ(diag.errorCount(), 1u);

  os.str("");
  diag.setWarningAsError(Warning::Division, false); // -Wno-error=division
  diag.warning(Warning::Division, SourceLoc{}, "slow");
  EXPECT_EQ(os.str(), "rigc: warning: slow [-Wdivision]\n");

  os.str("");
  diag.setWarningsEnabled(false); // -w
  diag.warning(Warning::Division, SourceLoc{}, "slow");
  EXPECT_EQ(os.str(), "");
}

TEST(Diagnostics, NoteOfADroppedWarningIsDroppedToo) {
  SourceManager sm;
  std::ostringstream os;
  DiagnosticEngine diag(sm, os);
  diag.warning(Warning::Division, SourceLoc{}, "off");
  diag.note(SourceLoc{}, "about the warning that was not printed");
  diag.error(SourceLoc{}, "shown");
  diag.note(SourceLoc{}, "about the error");
  EXPECT_EQ(os.str(), "rigc: error: shown\nrigc: note: about the error\n");
}

TEST(Diagnostics, ErrorLimitPrintsTheFatalLineOnceThenNothing) {
  SourceManager sm;
  std::ostringstream os;
  DiagnosticEngine diag(sm, os);
  diag.setErrorLimit(2);
  diag.error(SourceLoc{}, "one");
  diag.error(SourceLoc{}, "two");
  EXPECT_FALSE(diag.stopped());
  diag.error(SourceLoc{}, "three");
  diag.note(SourceLoc{}, "of three");
  diag.errorInFile("f", "four");
  diag.setWarningEnabled(Warning::Division, true);
  diag.warning(Warning::Division, SourceLoc{}, "a warning after the limit");
  EXPECT_TRUE(diag.stopped());
  EXPECT_EQ(os.str(), "rigc: error: one\nrigc: error: two\n"
                      "rigc: fatal error: too many errors emitted, stopping now [-ferror-limit=]\n");
  EXPECT_GT(diag.errorCount(), 2u);
}

TEST(Diagnostics, MutedErrorsAreNeitherPrintedNorCounted) {
  SourceManager sm;
  std::ostringstream os;
  DiagnosticEngine diag(sm, os);
  diag.setErrorsMuted(true);
  diag.error(SourceLoc{}, "follows from an earlier error");
  diag.note(SourceLoc{}, "its note");
  diag.warning(Warning::IntegerDivision, SourceLoc{}, "still printed");
  diag.setErrorsMuted(false);
  EXPECT_EQ(os.str(), "rigc: warning: still printed [-Winteger-division]\n");
  EXPECT_EQ(diag.errorCount(), 0u);
}

TEST(Diagnostics, ColorUsesClangsEscapes) {
  SourceManager sm;
  uint32_t f = sm.addBuffer("c.expr", "A.tx = 1 +;\n");
  std::ostringstream os;
  DiagnosticEngine diag(sm, os);
  diag.setColor(true);
  diag.error(SourceLoc{f, 1, 11}, "bad");
  EXPECT_EQ(os.str(), "\033[1mc.expr:1:11: \033[0m\033[0;1;31merror: \033[0m\033[1mbad\033[0m\n"
                      "A.tx = 1 +;\n"
                      "          \033[0;1;32m^\033[0m\n");
}

// The lexer and the parser stop at the limit: a long run of bad characters costs only its
// first errors. One '@' per 4 bytes: 100000 errors without a limit, and the tokens after
// the 21st error are never made.
TEST(ErrorLimit, TheLexerStopsReading) {
  std::string text;
  for (int i = 0; i < 100000; ++i)
    text += "x @ ";
  SourceManager sm;
  uint32_t f = sm.addBuffer("r.expr", text);
  std::ostringstream os;
  DiagnosticEngine diag(sm, os);
  diag.setErrorLimit(20);
  frontend::TextSource src;
  src.fileId = f;
  src.text = sm.text(f);
  std::vector<frontend::Token> tokens = frontend::tokenize(src, sm, diag);
  EXPECT_TRUE(diag.stopped());
  EXPECT_LE(tokens.size(), 22u); // 21 'x' before the 21st '@', and the end
  EXPECT_EQ(count(os.str(), ": error: "), 20u);
  EXPECT_EQ(count(os.str(), "fatal error: too many errors emitted"), 1u);
}

TEST(ErrorLimit, TheParserStopsToo) {
  // Statements that lex cleanly but do not parse: one error each.
  std::string text;
  for (int i = 0; i < 50000; ++i)
    text += "A.tx = (1 +;\n";
  SourceManager sm;
  uint32_t f = sm.addBuffer("p.expr", text);
  std::ostringstream os;
  DiagnosticEngine diag(sm, os);
  diag.setErrorLimit(5);
  frontend::TextSource src;
  src.fileId = f;
  src.text = sm.text(f);
  std::vector<ast::StmtPtr> body;
  EXPECT_FALSE(frontend::parseStatements(src, sm, diag, body));
  EXPECT_EQ(count(os.str(), ": error: "), 5u);
  EXPECT_EQ(os.str().find("p.expr:6:"), std::string::npos);
}

} // namespace
