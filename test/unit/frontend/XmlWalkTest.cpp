//===- XmlWalkTest.cpp - the raw XML walk agrees with tinyxml2 -------------===//
//
// frontend/XmlWalk.h promises the elements tinyxml2 finds, one for one, and
// attribute values decoded as tinyxml2 decodes them; readXmlBuffer reports an
// "internal error" wherever the two disagree. Random documents built from the
// constructs the walk must step over (comments, CDATA, processing
// instructions, quoted values holding markup, entities, CR line ends) must
// never produce one, and every <expression> they hold must be read.
//
//===----------------------------------------------------------------------===//
#include "frontend/XmlWalk.h"
#include "FrontendTestUtil.h"

#include <gtest/gtest.h>

#include <random>

using namespace rigc;
using namespace rigc::frontend;
using rigc::frontend::test::Harness;

namespace {

TEST(XmlWalk, DecodesAsTinyxml2WithTheOffsetOfEachByte) {
  // a &lt; b &#13;&#10; c &#xE9; (é as two bytes) \r\n -> one LF
  const std::string t = "a &lt; b&#13;&#10;c&#xE9;\r\nd";
  std::string decoded;
  std::vector<size_t> offsets;
  size_t errorAt;
  std::string message;
  ASSERT_TRUE(decodeXmlAttribute(t, 0, t.size(), decoded, offsets, errorAt, message)) << message;
  EXPECT_EQ(decoded, "a < b\r\nc\xC3\xA9\nd");
  ASSERT_EQ(offsets.size(), decoded.size() + 1);
  EXPECT_EQ(offsets[2], 2u);              // '<' comes from the '&' of &lt;
  EXPECT_EQ(offsets[5], 8u);              // '\r' from &#13;
  EXPECT_EQ(offsets[6], 13u);             // '\n' from &#10;
  EXPECT_EQ(offsets[8], offsets[9]);      // both bytes of é from &#xE9;
  EXPECT_EQ(offsets[10], 25u);            // the CR LF pair
  EXPECT_EQ(offsets.back(), t.size());
}

TEST(XmlWalk, RefusesAnAmpersandThatStartsNoReference) {
  for (std::string bad : {"a && b", "&foo;", "&#;", "&#x;", "&#X41;", "&#1a;", "&#0;", "&#x110000;", "x&#"}) {
    std::string decoded;
    std::vector<size_t> offsets;
    size_t errorAt = 99;
    std::string message;
    EXPECT_FALSE(decodeXmlAttribute(bad, 0, bad.size(), decoded, offsets, errorAt, message)) << bad;
    EXPECT_EQ(errorAt, bad.find('&')) << bad;
  }
}

TEST(XmlWalk, LoneCarriageReturnsBecomeLineFeeds) {
  EXPECT_EQ(withLoneCrAsLf("a\rb\r\nc\n\rd\r"), "a\nb\r\nc\n\nd\n");
}

/// A random piece of XML that is no element, or an element holding pieces.
std::string piece(std::mt19937 &rng, int depth, unsigned &expressions) {
  static const char *kMarkup[] = {
      "<!-- <expression ixp=\".O[0] = 9;\" o0=\"Z.tx\"/> -->",
      "<![CDATA[ <expression ixp=\"9\"/> ]]>",
      "text with > and ' and \" in it",
      "\r\n  ",
      "\r",
      "<x a='<expression ixp=\".O[0] = 9;\" o0=\"Z.tx\"/>'/>",
      "<y b=\"&lt;expression&gt;\" c='&#60;x/&#62;'></y>",
      "< z d=\"1\" />",
      "<w e=\"a\rb\"\r\n f='g'\t/>",
  };
  std::uniform_int_distribution<int> pick(0, 11);
  int k = pick(rng);
  if (k < 9)
    return kMarkup[k];
  if (k == 9 || depth > 4) {
    ++expressions;
    return "<expression ixp=\"if (.I[0] &gt; 0)&#13;&#10;{.O[0] = .I[0] * " + std::to_string(k) +
           ";}\" o0=\"Out" + std::to_string(expressions) + ".tx\" i0=\"In.ry\"\r\n init='1'/>";
  }
  std::string inner;
  for (int n = pick(rng) % 4; n > 0; --n)
    inner += piece(rng, depth + 1, expressions);
  return "<group name=\"g\">" + inner + "</group >";
}

TEST(XmlWalk, AgreesWithTinyxml2OnRandomDocuments) {
  std::mt19937 rng(20261216);
  for (int round = 0; round < 400; ++round) {
    unsigned expressions = 0;
    std::string doc = "<?xml version=\"1.0\"?>\r<!DOCTYPE rig>\n<rig>";
    for (int n = 0; n < 6; ++n)
      doc += piece(rng, 0, expressions);
    doc += "</rig>\n<!-- end -->\n";
    Harness h;
    std::vector<ast::Expression> out;
    bool ok = readXmlBuffer(h.add(doc, "random.xml"), h.sm, h.diag, out, /*allowEmpty=*/true);
    ASSERT_TRUE(ok) << h.text() << "\n" << doc;
    EXPECT_EQ(out.size(), expressions) << doc;
    EXPECT_EQ(h.text().find("internal error"), std::string::npos) << h.text();
    for (const ast::Expression &e : out)
      EXPECT_EQ(e.inputs, std::vector<std::string>{"In.rotateY"});
  }
}

} // namespace
