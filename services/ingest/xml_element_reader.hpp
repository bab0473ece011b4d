#pragma once
// A small XML element reader for the CCSDS NDM/XML messages dragfleet reads (OMM): elements, attributes and text,
// enough for data files and nothing more. Skipped: the XML declaration and processing instructions, comments,
// a DOCTYPE without an internal subset. Namespace prefixes are dropped from names ("ndm:omm" -> "omm"). Text is
// decoded (the five predefined entities, &#N; and &#xH;, CDATA sections). No DTD, no external entities: nothing
// is ever fetched or expanded beyond the predefined entities.
//
// Malformed text (an unclosed or mismatched tag, a bad attribute, an unknown entity) throws ParseError
// "line N: ...".
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace dragfleet::ingest {

struct XmlElement {
  std::string name;  //!< local name (prefix dropped)
  std::map<std::string, std::string> attributes;
  std::string text;  //!< the element's own character data, concatenated, not trimmed
  std::vector<XmlElement> children;
  int line = 0;  //!< line of the start tag
};

/// The document's root element. Throws ParseError.
XmlElement parse_xml_document(std::string_view text);

}  // namespace dragfleet::ingest
