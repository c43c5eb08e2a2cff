//===- SourceLimitsTest.cpp - source buffers: BOM, long lines, file size ----===//
//
// Regression tests for issue 7's bad-input catalogue, at the level of
// support/Diagnostics: a UTF-8 byte order mark is dropped so columns count
// from the first visible character; a diagnostic on a very long line shows a
// window around the column instead of the whole line; a file above the input
// size limit (64 MiB) is refused by SourceManager::addFile with a message.
// Expected columns are counted by hand in each test.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "support/Diagnostics.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

using namespace rigc;

TEST(SourceLimits, ByteOrderMarkIsDropped) {
  SourceManager sm;
  uint32_t id = sm.addBuffer("bom.expr", "\xEF\xBB\xBF" "A.tx = 1;");
  EXPECT_EQ(sm.text(id), "A.tx = 1;");
  // The '=' is byte 5 (0-based) of the visible text: column 6.
  SourceLoc loc = sm.locForOffset(id, 5);
  EXPECT_EQ(loc.line, 1u);
  EXPECT_EQ(loc.column, 6u);
}

TEST(SourceLimits, ByteOrderMarkFileCompilesLikeWithout) {
  SourceManager sm;
  std::ostringstream out;
  DiagnosticEngine diag(sm, out);
  std::vector<ast::Expression> withBom, without;
  uint32_t a = sm.addBuffer("a.expr", "\xEF\xBB\xBF" "A.tx = B.ty * 2;\n");
  uint32_t b = sm.addBuffer("b.expr", "A.tx = B.ty * 2;\n");
  ASSERT_TRUE(frontend::readExprBuffer(a, "a", sm, diag, withBom)) << out.str();
  ASSERT_TRUE(frontend::readExprBuffer(b, "b", sm, diag, without)) << out.str();
  ASSERT_EQ(withBom.size(), 1u);
  EXPECT_EQ(withBom[0].outputs, without[0].outputs);
  EXPECT_EQ(withBom[0].inputs, without[0].inputs);
}

TEST(SourceLimits, LongLineIsShownAsAWindow) {
  // 10000 'x', then '!' at column 10001, then 10000 'y'.
  std::string line = std::string(10000, 'x') + "!" + std::string(10000, 'y');
  SourceManager sm;
  uint32_t id = sm.addBuffer("long.expr", line);
  std::ostringstream out;
  DiagnosticEngine diag(sm, out);
  diag.error(sm.locForOffset(id, 10000), "bad");
  std::string text = out.str();
  EXPECT_LT(text.size(), 1200u) << "the whole 20 KB line was printed";
  std::istringstream lines(text);
  std::string header, shown, caret;
  std::getline(lines, header);
  std::getline(lines, shown);
  std::getline(lines, caret);
  EXPECT_EQ(header, "long.expr:1:10001: error: bad");
  // The window starts 256 bytes before the column, after "...".
  EXPECT_EQ(shown.substr(0, 3), "...");
  EXPECT_EQ(shown.substr(shown.size() - 3), "...");
  size_t caretAt = caret.find('^');
  ASSERT_NE(caretAt, std::string::npos);
  EXPECT_EQ(caretAt, 3u + 256u);
  EXPECT_EQ(shown[caretAt], '!');
}

TEST(SourceLimits, ShortLineIsShownWhole) {
  SourceManager sm;
  uint32_t id = sm.addBuffer("s.expr", "A.tx = 1 +;");
  std::ostringstream out;
  DiagnosticEngine diag(sm, out);
  diag.error(sm.locForOffset(id, 10), "bad");
  EXPECT_EQ(out.str(), "s.expr:1:11: error: bad\nA.tx = 1 +;\n          ^\n");
}

TEST(SourceLimits, FileAboveTheSizeLimitIsRefused) {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("rigc-big-" + std::to_string(::getpid()) + ".expr");
  {
    std::ofstream f(path, std::ios::binary);
    std::string chunk(1 << 20, ' ');
    for (int i = 0; i < 65; ++i) // 65 MiB > the 64 MiB limit
      f << chunk;
  }
  SourceManager sm;
  std::string error;
  EXPECT_EQ(sm.addFile(path.string(), error), 0u);
  EXPECT_NE(error.find("is larger than 64 MiB"), std::string::npos) << error;
  std::filesystem::remove(path);
}

TEST(SourceLimits, FileBelowTheSizeLimitIsRead) {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("rigc-small-" + std::to_string(::getpid()) + ".expr");
  {
    std::ofstream f(path, std::ios::binary);
    f << std::string(200000, ' ') << "A.tx = 1;";
  }
  SourceManager sm;
  std::string error;
  uint32_t id = sm.addFile(path.string(), error);
  ASSERT_NE(id, 0u) << error;
  EXPECT_EQ(sm.text(id).size(), 200009u);
  std::filesystem::remove(path);
}
