// CCSDS OEM KVN reader: details met on real files (issue 22). References: the OEM 3.0 header keywords
// CLASSIFICATION and MESSAGE_ID of CCSDS 502.0-B-3 (absent from 502.0-B-2, so refused in 1.0/2.0 messages); the
// UTF-8 byte-order mark EF BB BF (Unicode 15.0 Sec. 23.8); line ends LF, CR LF and CR. Each test was run against
// the reader before the fix and failed there (the refusal, the whole file echoed, the message cut at the NUL).
#include <gtest/gtest.h>

#include <string>

#include "services/ingest/oem_reader.hpp"

namespace {

using dragfleet::ingest::OemMessage;
using dragfleet::ingest::OemParseError;
using dragfleet::ingest::parse_oem;

std::string header(const std::string& version, const std::string& extra) {
  return "CCSDS_OEM_VERS = " + version + "\n" + extra + "CREATION_DATE = 2024-01-01T00:00:00\nORIGINATOR = TEST\n";
}

const std::string kSegment =
    "META_START\nOBJECT_NAME = SAT\nOBJECT_ID = 2024-001A\nCENTER_NAME = EARTH\nREF_FRAME = GCRF\n"
    "TIME_SYSTEM = UTC\nSTART_TIME = 2024-01-02T00:00:00\nSTOP_TIME = 2024-01-02T00:02:00\nMETA_STOP\n"
    "2024-01-02T00:00:00 6878.137 0 0 0 7.6 0\n"
    "2024-01-02T00:01:00 6877.9 456.0 0 -0.5 7.59 0\n";

std::string what_of(const std::string& text) {
  try {
    parse_oem(text);
  } catch (const OemParseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t k = s.find(from); k != std::string::npos; k = s.find(from, k + to.size())) s.replace(k, from.size(), to);
  return s;
}

TEST(OemReaderRealFiles, AcceptsTheVersion3HeaderKeywordsAndKeepsThem) {
  const OemMessage m =
      parse_oem(header("3.0", "CLASSIFICATION = UNCLASSIFIED // TEST\nMESSAGE_ID = OEM-2024-001\n") + kSegment);
  EXPECT_EQ(m.header.classification.value_or(""), "UNCLASSIFIED // TEST");
  EXPECT_EQ(m.header.message_id.value_or(""), "OEM-2024-001");
  EXPECT_EQ(m.state_count(), 2u);
}

TEST(OemReaderRealFiles, RefusesClassificationBeforeVersion3) {
  try {
    parse_oem(header("2.0", "CLASSIFICATION = UNCLASSIFIED\n") + kSegment);
    FAIL() << "CLASSIFICATION accepted in a 2.0 message";
  } catch (const OemParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.keyword(), "CLASSIFICATION");
    EXPECT_NE(std::string(e.what()).find("added in version 3.0"), std::string::npos) << e.what();
  }
}

TEST(OemReaderRealFiles, SkipsAUtf8ByteOrderMark) {
  const OemMessage m = parse_oem("\xEF\xBB\xBF" + header("2.0", "") + kSegment);
  EXPECT_EQ(m.header.version, "2.0");
  EXPECT_EQ(m.state_count(), 2u);
  // Only at the start: elsewhere the three bytes are not a mark, and the line they begin is refused.
  const std::string what = what_of(header("2.0", "") + "\xEF\xBB\xBF" + kSegment);
  EXPECT_EQ(what.rfind("line 4: ", 0), 0u) << what;
}

TEST(OemReaderRealFiles, ReadsCrOnlyAndMixedLineEnds) {
  const std::string lf = header("2.0", "") + kSegment;
  const OemMessage cr = parse_oem(replace_all(lf, "\n", "\r"));
  EXPECT_EQ(cr.state_count(), 2u);
  EXPECT_EQ(cr.segments[0].states[1].line, 14);  // one line per CR, as with LF
  const OemMessage crlf = parse_oem(replace_all(lf, "\n", "\r\n"));
  EXPECT_EQ(crlf.segments[0].states[1].line, 14);  // CR LF is one line end, not two
  std::string mixed = replace_all(lf, "\n", "\r\n");
  mixed = replace_all(mixed, "META_STOP\r\n", "META_STOP\r");
  EXPECT_EQ(parse_oem(mixed).segments[0].states[1].line, 14);
}

TEST(OemReaderRealFiles, ErrorsOnCrOnlyFilesNameTheLineAndQuoteOnlyIt) {
  std::string bad = replace_all(header("2.0", "") + kSegment, "\n", "\r");
  bad = replace_all(bad, "6877.9 456.0", "6877.9 x456.0");
  const std::string what = what_of(bad);
  EXPECT_EQ(what.rfind("line 14: ", 0), 0u) << what;
  EXPECT_LT(what.size(), 200u) << what;
  EXPECT_EQ(what.find("CCSDS_OEM_VERS"), std::string::npos) << what;  // not the whole file
}

TEST(OemReaderRealFiles, QuotesAtMost80BytesOfALongLine) {
  const std::string garbage(5000, 'Q');
  const std::string what = what_of(header("2.0", "") + garbage + "\n" + kSegment);
  EXPECT_EQ(what.rfind("line 4: ", 0), 0u) << what;
  EXPECT_NE(what.find("'" + std::string(80, 'Q') + "...' (5000 bytes)"), std::string::npos) << what;
  EXPECT_EQ(what.find(std::string(81, 'Q')), std::string::npos);
  // Also a long data token handed to the epoch parser, and a long malformed keyword.
  const std::string epoch_what = what_of(header("2.0", "") + replace_all(kSegment, "2024-01-02T00:01:00 ", garbage + " "));
  EXPECT_LT(epoch_what.size(), 300u) << epoch_what;
  const std::string key_what = what_of(header("2.0", std::string(3000, 'k') + " = 1\n") + kSegment);
  EXPECT_LT(key_what.size(), 300u) << key_what;
}

TEST(OemReaderRealFiles, EscapesControlBytesSoANulDoesNotCutTheMessage) {
  std::string bad = header("2.0", "") + kSegment;
  bad = replace_all(bad, "6877.9 456.0", std::string("6877.9 45\0" "6.0\x1b[2J", 17));
  const std::string what = what_of(bad);
  EXPECT_NE(what.find("'45\\x006.0\\x1B[2J'"), std::string::npos) << what;
  EXPECT_NE(what.find("is not a number"), std::string::npos) << what;  // the text after the quote survives
  for (const char c : what) {
    EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7F) << int(c);
  }
}

}  // namespace
