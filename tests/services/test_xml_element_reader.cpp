// The small XML element reader of services/ingest (used by the OMM XML reader).
#include <gtest/gtest.h>

#include "astro/core/errors.hpp"
#include "services/ingest/xml_element_reader.hpp"

namespace dragfleet::ingest {
namespace {

TEST(XmlElementReader, ElementsAttributesTextAndLines) {
  const XmlElement root = parse_xml_document(
      "\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!-- c -->\n<ns:a x='1' y=\"&lt;2&gt;\">\n  <b>t&amp;u &#65;&#x42;</b>\n"
      "  <c/><d><![CDATA[<raw>]]></d>\n</ns:a>\n");
  EXPECT_EQ(root.name, "a");
  EXPECT_EQ(root.line, 3);
  EXPECT_EQ(root.attributes.at("x"), "1");
  EXPECT_EQ(root.attributes.at("y"), "<2>");
  ASSERT_EQ(root.children.size(), 3u);
  EXPECT_EQ(root.children[0].text, "t&u AB");
  EXPECT_EQ(root.children[0].line, 4);
  EXPECT_TRUE(root.children[1].children.empty());
  EXPECT_EQ(root.children[2].text, "<raw>");
}

TEST(XmlElementReader, MalformedDocumentsAreRefusedWithTheLine) {
  const auto error = [](const std::string& text) {
    try {
      parse_xml_document(text);
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("parsed");
  };
  EXPECT_EQ(error("<a>\n<b></a>").rfind("line 2", 0), 0u);
  EXPECT_NE(error("<a>").find("not closed"), std::string::npos);
  EXPECT_NE(error("<a x=1/>").find("not quoted"), std::string::npos);
  EXPECT_NE(error("<a>&bogus;</a>").find("unknown entity"), std::string::npos);
  EXPECT_NE(error("<!DOCTYPE a [<!ENTITY e \"x\">]><a/>").find("internal subset"), std::string::npos);
  EXPECT_NE(error("<a/><b/>").find("after the root"), std::string::npos);
  EXPECT_NE(error(std::string(40, '<') ).find("line 1"), std::string::npos);
  std::string deep;
  for (int k = 0; k < 40; ++k) deep += "<a>";
  EXPECT_NE(error(deep).find("nested deeper"), std::string::npos);
}

}  // namespace
}  // namespace dragfleet::ingest
