//===- XmlWalk.cpp - where each element and attribute of an XML file is ----===//
//
// The walk follows tinyxml2's own reading (XMLDocument::Identify and the
// ParseDeep of each node type): at a '<', `<?` runs to `?>`, `<!--` to
// `-->`, `<![CDATA[` to `]]>`, any other `<!` to the first `>`, `</` closes
// an element, and anything else is an element whose attributes are
// `name = "value"` or `name = 'value'` with the value running to its own
// quote, whatever it holds. Names and whitespace use tinyxml2's character
// classes. The document was accepted by tinyxml2 first, so the walk meets
// no malformed tag; it only refuses what tinyxml2 would have lost.
//
//===----------------------------------------------------------------------===//
#include "frontend/XmlWalk.h"

#include "support/Utf8.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace rigc::frontend {

namespace {

// tinyxml2's XMLUtil::IsWhiteSpace, IsNameStartChar and IsNameChar.
bool isXmlSpace(char c) {
  unsigned char u = static_cast<unsigned char>(c);
  return u < 0x80 && std::isspace(u);
}
bool isNameStart(char c) {
  unsigned char u = static_cast<unsigned char>(c);
  return u >= 0x80 || std::isalpha(u) || c == ':' || c == '_';
}
bool isNameChar(char c) {
  return isNameStart(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-';
}

class Walk {
public:
  Walk(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag,
       std::vector<XmlRawElement> &out)
      : fileId_(fileId), sm_(sm), t_(sm.text(fileId)), diag_(diag), out_(out) {}

  bool run() {
    if (size_t nul = t_.find('\0'); nul != std::string_view::npos)
      return fail(nul, "NUL byte in an XML file (tinyxml2 would silently stop reading here)");
    while (pos_ < t_.size()) {
      if (isXmlSpace(t_[pos_])) {
        ++pos_;
      } else if (t_[pos_] != '<') {
        if (!text())
          return false;
      } else if (!markup()) {
        return false;
      }
    }
    return true;
  }

private:
  bool fail(size_t at, const std::string &message) {
    diag_.error(sm_.locForOffset(fileId_, at), message);
    return false;
  }

  /// Character data: inside an element it is skipped; outside, refused.
  bool text() {
    if (depth_ == 0)
      return outside(pos_, "text");
    const size_t next = t_.find('<', pos_);
    pos_ = next == std::string_view::npos ? t_.size() : next;
    return true;
  }

  /// Content other than whitespace, comments and processing instructions
  /// outside the root element.
  bool outside(size_t at, const char *what) {
    if (rootClosed_)
      return fail(at, std::string(what) + " after the root element '" + std::string(rootName_) +
                          "' ended: an XML document ends with its root element (remove it, or "
                          "move it inside)");
    return fail(at, std::string(what) + " before the root element: an XML document holds one root "
                                        "element");
  }

  /// Skips a `header ... terminator` construct, searching for the terminator
  /// after the header as tinyxml2 does (so `<!-->` is no whole comment).
  void skipPast(size_t headerLength, const char *terminator) {
    const size_t end = t_.find(terminator, pos_ + headerLength);
    pos_ = end == std::string_view::npos ? t_.size() : end + std::strlen(terminator);
  }

  bool markup() {
    const std::string_view rest = t_.substr(pos_);
    if (rest.substr(0, 2) == "<?") {
      skipPast(2, "?>");
    } else if (rest.substr(0, 4) == "<!--") {
      skipPast(4, "-->");
    } else if (rest.substr(0, 9) == "<![CDATA[") {
      if (depth_ == 0)
        return outside(pos_, "a CDATA section");
      skipPast(9, "]]>");
    } else if (rest.substr(0, 2) == "<!") {
      return declaration();
    } else if (rest.substr(0, 2) == "</") {
      return endTag(pos_ + 2);
    } else {
      return startTag();
    }
    return true;
  }

  /// `<!DOCTYPE ...>` and other `<!` declarations: to the first '>', as tinyxml2.
  bool declaration() {
    const size_t begin = pos_;
    const size_t end = std::min(t_.find('>', pos_), t_.size());
    // Only up to the '>': searching the whole rest would make many <!...> quadratic.
    const size_t subset = t_.substr(0, end).find('[', pos_);
    if (depth_ == 0 && rootClosed_)
      return outside(begin, "a declaration");
    if (subset != std::string_view::npos)
      return fail(subset, "a DOCTYPE with an internal subset ('[...]') is not supported: rigc "
                          "reads no DTD, so its entities would be left unexpanded");
    pos_ = end == t_.size() ? end : end + 1;
    return true;
  }

  /// `</name ...>`: to the '>' past any quoted value (tinyxml2 reads
  /// attributes even there).
  bool endTag(size_t afterSlash) {
    skipTagBody(afterSlash);
    if (depth_ > 0 && --depth_ == 0)
      rootClosed_ = true;
    return true;
  }

  bool startTag() {
    const size_t begin = pos_;
    size_t p = begin + 1;
    while (p < t_.size() && isXmlSpace(t_[p])) // tinyxml2 reads `< rig>` and `< /rig>` too
      ++p;
    if (p < t_.size() && t_[p] == '/')
      return endTag(p + 1);
    if (depth_ == 0 && rootClosed_)
      return outside(begin, "an element");
    const size_t nameBegin = p;
    while (p < t_.size() && isNameChar(t_[p]))
      ++p;
    XmlRawElement element;
    element.name = t_.substr(nameBegin, p - nameBegin);
    element.begin = begin;
    bool selfClosing = false;
    for (;;) {
      while (p < t_.size() && isXmlSpace(t_[p]))
        ++p;
      if (p >= t_.size() || t_[p] == '>') {
        ++p;
        break;
      }
      if (t_[p] == '/') { // "/>", as tinyxml2 accepted it
        selfClosing = true;
        p += 2;
        break;
      }
      p = attribute(p, element);
    }
    if (depth_ == 0)
      rootName_ = element.name;
    out_.push_back(std::move(element));
    if (!selfClosing)
      ++depth_;
    else if (depth_ == 0)
      rootClosed_ = true;
    pos_ = p;
    return true;
  }

  /// name ws* '=' ws* quote value quote; returns the offset past it.
  size_t attribute(size_t p, XmlRawElement &element) {
    const size_t nameBegin = p;
    while (p < t_.size() && isNameChar(t_[p]))
      ++p;
    XmlRawAttribute a;
    a.name = t_.substr(nameBegin, p - nameBegin);
    while (p < t_.size() && (isXmlSpace(t_[p]) || t_[p] == '='))
      ++p;
    if (p >= t_.size())
      return p;
    const char quote = t_[p];
    a.valueBegin = p + 1;
    const size_t close = t_.find(quote, a.valueBegin);
    a.valueEnd = close == std::string_view::npos ? t_.size() : close;
    element.attributes.push_back(a);
    return a.valueEnd + 1;
  }

  void skipTagBody(size_t p) {
    while (p < t_.size() && t_[p] != '>') {
      if (t_[p] == '"' || t_[p] == '\'') {
        const size_t close = t_.find(t_[p], p + 1);
        p = close == std::string_view::npos ? t_.size() : close + 1;
      } else {
        ++p;
      }
    }
    pos_ = p < t_.size() ? p + 1 : p;
  }

  uint32_t fileId_;
  const SourceManager &sm_;
  std::string_view t_;
  DiagnosticEngine &diag_;
  std::vector<XmlRawElement> &out_;
  size_t pos_ = 0;
  unsigned depth_ = 0;
  bool rootClosed_ = false;
  std::string_view rootName_;
};


/// `&#N;` or `&#xN;` at t[p] (before `end`): its length and code point, or 0.
size_t characterReference(std::string_view t, size_t p, size_t end, unsigned long &cp) {
  const bool hex = p + 2 < end && t[p + 2] == 'x'; // lowercase only, as XML and tinyxml2
  size_t q = p + (hex ? 3 : 2);
  const size_t digits = q;
  cp = 0;
  for (; q < end && (hex ? std::isxdigit(static_cast<unsigned char>(t[q]))
                         : std::isdigit(static_cast<unsigned char>(t[q])));
       ++q) {
    const unsigned digit = std::isdigit(static_cast<unsigned char>(t[q]))
                               ? unsigned(t[q] - '0')
                               : unsigned(std::tolower(static_cast<unsigned char>(t[q])) - 'a' + 10);
    cp = cp > 0x10FFFF ? cp : cp * (hex ? 16 : 10) + digit; // saturates past the last code point
  }
  if (q == digits || q >= end || t[q] != ';')
    return 0;
  return q + 1 - p;
}

} // namespace

bool walkXml(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag,
             std::vector<XmlRawElement> &elements) {
  return Walk(fileId, sm, diag, elements).run();
}

bool decodeXmlAttribute(std::string_view t, size_t begin, size_t end, std::string &decoded,
                        std::vector<size_t> &offsets, size_t &errorAt, std::string &message) {
  static const struct {
    std::string_view name;
    char ch;
  } kNamed[] = {{"quot", '"'}, {"amp", '&'}, {"apos", '\''}, {"lt", '<'}, {"gt", '>'}};
  decoded.reserve(decoded.size() + (end - begin));
  offsets.reserve(offsets.size() + (end - begin) + 1);
  size_t p = begin;
  while (p < end) {
    const size_t at = p;
    const char c = t[p];
    if (c == '\r' || c == '\n') { // CR LF, LF CR, CR and LF are each one LF
      const char pair = c == '\r' ? '\n' : '\r';
      p += p + 1 < end && t[p + 1] == pair ? 2 : 1;
      decoded += '\n';
      offsets.push_back(at);
      continue;
    }
    if (c != '&') {
      decoded += c;
      offsets.push_back(p++);
      continue;
    }
    size_t length = 0;
    if (p + 1 < end && t[p + 1] == '#') {
      unsigned long cp;
      length = characterReference(t, p, end, cp);
      if (length && (cp == 0 || cp > 0x10FFFF)) {
        errorAt = at;
        message = "character reference '" + std::string(t.substr(at, length)) +
                  "' is not a character (XML allows 1 to 0x10FFFF)";
        return false;
      }
      if (length) {
        const size_t before = decoded.size();
        appendUtf8(decoded, cp);
        offsets.insert(offsets.end(), decoded.size() - before, at);
      }
    } else {
      for (const auto &n : kNamed)
        if (t.substr(p + 1, n.name.size()) == n.name && p + 1 + n.name.size() < end &&
            t[p + 1 + n.name.size()] == ';') {
          decoded += n.ch;
          offsets.push_back(at);
          length = n.name.size() + 2;
          break;
        }
    }
    if (length == 0) {
      errorAt = at;
      message = "'&' in an XML attribute must start a reference (&amp; &lt; &gt; &quot; &apos; "
                "&#N; &#xN;): write '&' as '&amp;' ('&&' as '&amp;&amp;')";
      return false;
    }
    p += length;
  }
  offsets.push_back(end);
  return true;
}

std::string withLoneCrAsLf(std::string_view text) {
  std::string copy(text);
  for (size_t i = 0; i < copy.size(); ++i)
    if (copy[i] == '\r' && (i + 1 >= copy.size() || copy[i + 1] != '\n'))
      copy[i] = '\n';
  return copy;
}

} // namespace rigc::frontend
