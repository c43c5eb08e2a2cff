//===- XmlWalk.h - where each element and attribute of an XML file is ------===//
//
// tinyxml2 checks an XML document and gives each attribute's decoded value,
// but no positions (only an element's line). The XML reader needs the byte
// offset of every attribute value, to point a diagnostic inside `ixp` at its
// line:column in the file. walkXml is that second reading: a tokenizer walk
// over the raw text that steps over quoted attribute values, comments,
// CDATA sections, processing instructions and the DOCTYPE the way tinyxml2
// does, so it finds exactly tinyxml2's elements, in tinyxml2's pre-order,
// each with its attributes in order and the raw position of each value. A
// `<expression` inside an attribute value is text, not an element.
//
// It is stricter than tinyxml2 where tinyxml2 silently loses content: a
// NUL byte anywhere (tinyxml2 stops reading there), and anything after the
// root element other than whitespace, comments and processing instructions
// (a second root, text) are errors; so is text before the root and a DOCTYPE
// with an internal subset (entities tinyxml2 would leave unexpanded).
//
// decodeXmlAttribute decodes a value with tinyxml2's rules (the five named
// entities, `&#N;` and `&#xN;`, line ends normalized to LF), recording the
// file offset each decoded byte came from; an `&` that does not start such
// a reference is an error rather than tinyxml2's literal (or, after an
// earlier reference, garbled) byte.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "support/Diagnostics.h"

#include <string>
#include <string_view>
#include <vector>

namespace rigc::frontend {

struct XmlRawAttribute {
  std::string_view name;
  size_t valueBegin = 0; ///< offset of the first byte inside the quotes
  size_t valueEnd = 0;   ///< offset of the closing quote
};

struct XmlRawElement {
  std::string_view name;
  size_t begin = 0; ///< offset of its '<'
  std::vector<XmlRawAttribute> attributes;
};

/// Every element of registered buffer `fileId`, in document order. Returns
/// false after diagnosing content rigc refuses (see the header comment). The
/// walk never reads out of bounds, but its elements are tinyxml2's only for a
/// document tinyxml2 accepts.
bool walkXml(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag,
             std::vector<XmlRawElement> &elements);

/// Decodes text[begin, end) as an attribute value, appending to `decoded`
/// and, per decoded byte, the offset of what it came from to `offsets`
/// (plus one entry for `end`). On a bad reference returns false with
/// `errorAt` its offset and `message` what is wrong.
bool decodeXmlAttribute(std::string_view text, size_t begin, size_t end, std::string &decoded,
                        std::vector<size_t> &offsets, size_t &errorAt, std::string &message);

/// `text` with each lone CR (not before an LF) made an LF: the same offsets,
/// and tinyxml2, which counts only LFs, then numbers lines as the
/// SourceManager does (a file with CR line ends is not all on line 1).
std::string withLoneCrAsLf(std::string_view text);

} // namespace rigc::frontend
