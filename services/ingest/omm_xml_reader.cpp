// OMM in XML (CCSDS 505.0-B NDM/XML): <omm id="CCSDS_OMM_VERS" version="2.0"> with <header> and <body><segment>
// <metadata>/<data>; the keywords are the names of the leaf elements.
#include "services/ingest/omm_reader.hpp"
#include "services/ingest/xml_element_reader.hpp"

namespace dragfleet::ingest {

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

/// Every leaf element under `e` as a field, in document order (USER_DEFINED elements carry their name in an
/// attribute and are not elements of the set).
void collect_fields(const XmlElement& e, std::vector<OmmField>& out) {
  for (const XmlElement& child : e.children) {
    if (child.children.empty()) {
      if (child.name != "USER_DEFINED") out.push_back({child.name, trimmed(child.text), child.line});
    } else {
      collect_fields(child, out);
    }
  }
}

void collect_messages(const XmlElement& e, std::vector<OmmMessage>& out) {
  if (e.name != "omm") {
    for (const XmlElement& child : e.children) collect_messages(child, out);
    return;
  }
  const auto version = e.attributes.find("version");
  if (version == e.attributes.end()) throw OmmParseError(e.line, "CCSDS_OMM_VERS", "<omm> without a version attribute");
  std::vector<OmmField> fields{{"CCSDS_OMM_VERS", version->second, e.line}};
  collect_fields(e, fields);
  out.push_back(build_omm(fields, false));
}

}  // namespace

std::vector<OmmMessage> parse_omm_xml(std::string_view text) {
  const XmlElement root = parse_xml_document(text);
  std::vector<OmmMessage> out;
  collect_messages(root, out);
  if (out.empty()) throw OmmParseError(root.line, "omm", "no <omm> element in the document (root <" + root.name + ">)");
  return out;
}

}  // namespace dragfleet::ingest
