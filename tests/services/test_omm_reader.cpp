// CCSDS OMM readers (KVN, XML, CelesTrak JSON): issue 23's acceptance - a TLE, an OMM KVN, an OMM XML and an OMM
// JSON of the same object give identical element sets and identical SGP4 states - and the refusals naming the
// keyword (eccentricity >= 1, mean motion 0, an unparsable number, a missing keyword, a keyword given twice).
#include <gtest/gtest.h>

#include "astro/sgp4/sgp4_propagator.hpp"
#include "astro/sgp4/tle.hpp"
#include "services/ingest/omm_reader.hpp"
#include "tests/services/iss_element_set.hpp"

namespace dragfleet::ingest {
namespace {

using astro::sgp4::GpElementSet;

// The ISS element set of CelesTrak's format description, in the four forms as CelesTrak prints them.
using dragfleet::testing::iss::kJson;
using dragfleet::testing::iss::kKvn;
using dragfleet::testing::iss::kTle;
using dragfleet::testing::iss::kXml;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

template <class Parse>
OmmParseError omm_error(Parse parse, const std::string& text) {
  try {
    parse(text);
  } catch (const OmmParseError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed:\n" << text;
  return OmmParseError(0, "", "");
}

const auto kvn = [](const std::string& t) { return parse_omm_kvn(t); };
const auto xml = [](const std::string& t) { return parse_omm_xml(t); };
const auto json = [](const std::string& t) { return parse_omm_json(t); };

TEST(OmmReader, FourFormsOfOneObjectGiveIdenticalElementsAndStates) {
  const GpElementSet tle = astro::sgp4::parse_tle_text(kTle).at(0);
  const GpElementSet from_kvn = parse_omm_kvn(kKvn).elements;
  const auto xml_messages = parse_omm_xml(kXml);
  const auto json_messages = parse_omm_json(kJson);
  ASSERT_EQ(xml_messages.size(), 1u);
  ASSERT_EQ(json_messages.size(), 1u);
  EXPECT_EQ(tle.object_id, "1998-067A");
  EXPECT_EQ(from_kvn, tle);
  EXPECT_EQ(xml_messages[0].elements, tle);
  EXPECT_EQ(json_messages[0].elements, tle);
  EXPECT_EQ(xml_messages[0].version, "2.0");
  EXPECT_EQ(parse_omm_kvn(kKvn).comments.at(0), "GENERATED VIA SPACE-TRACK.ORG API");

  const astro::sgp4::Sgp4Propagator reference(tle);
  for (const GpElementSet& s : {from_kvn, xml_messages[0].elements, json_messages[0].elements}) {
    const astro::sgp4::Sgp4Propagator p(s);
    for (const double t : {0.0, 90.0, 1440.0, -720.0}) {
      const auto a = reference.propagate_minutes(t);
      const auto b = p.propagate_minutes(t);
      ASSERT_TRUE(a.ok());
      EXPECT_EQ(a.r_teme_m, b.r_teme_m) << t;  // to the bit
      EXPECT_EQ(a.v_teme_m_s, b.v_teme_m_s) << t;
      EXPECT_EQ(a.epoch, b.epoch);
    }
  }
}

TEST(OmmReader, Version3AndSpaceTrackJsonWithStringsAndExtras) {
  EXPECT_EQ(parse_omm_kvn(replaced(kKvn, "CCSDS_OMM_VERS = 2.0", "CCSDS_OMM_VERS = 3.0")).version, "3.0");
  // Space-Track serves every value as a string, plus catalogue fields, nulls and TLE lines.
  const std::string space_track = R"json([{"CCSDS_OMM_VERS":"2.0","CREATION_DATE":"2008-09-20T13:00:00",
    "ORIGINATOR":"18 SPCS","OBJECT_NAME":"ISS (ZARYA)","OBJECT_ID":"1998-067A","CENTER_NAME":"EARTH",
    "REF_FRAME":"TEME","TIME_SYSTEM":"UTC","MEAN_ELEMENT_THEORY":"SGP4","EPOCH":"2008-09-20T12:25:40.104192",
    "MEAN_MOTION":"15.72125391","ECCENTRICITY":"0.00067030","INCLINATION":"51.6416","RA_OF_ASC_NODE":"247.4627",
    "ARG_OF_PERICENTER":"130.5360","MEAN_ANOMALY":"325.0288","EPHEMERIS_TYPE":"0","CLASSIFICATION_TYPE":"U",
    "NORAD_CAT_ID":"25544","ELEMENT_SET_NO":"292","REV_AT_EPOCH":"56353","BSTAR":"-0.00001160600000",
    "MEAN_MOTION_DOT":"-0.00002182","MEAN_MOTION_DDOT":"0.0000000000000","SEMIMAJOR_AXIS":"6723.951",
    "OBJECT_TYPE":"PAYLOAD","RCS_SIZE":"LARGE","DECAY_DATE":null,
    "TLE_LINE1":"1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927"}])json";
  EXPECT_EQ(parse_omm_json(space_track).at(0).elements, astro::sgp4::parse_tle_text(kTle).at(0));
  // One object instead of an array.
  const std::string one(kJson);
  EXPECT_EQ(parse_omm_json(one.substr(1, one.size() - 2)).size(), 1u);
}

TEST(OmmReader, EccentricityOfOneOrMoreIsRefusedNamingTheKeyword) {
  const OmmParseError k = omm_error(kvn, replaced(kKvn, "ECCENTRICITY = .0006703", "ECCENTRICITY = 1.0"));
  EXPECT_EQ(k.keyword(), "ECCENTRICITY");
  EXPECT_EQ(k.line(), 15);
  EXPECT_EQ(omm_error(xml, replaced(kXml, ">.0006703<", ">1.2<")).keyword(), "ECCENTRICITY");
  const OmmParseError j = omm_error(json, replaced(kJson, "0.0006703", "1.0"));
  EXPECT_EQ(j.keyword(), "ECCENTRICITY");
  EXPECT_NE(std::string(j.what()).find("element set 1"), std::string::npos);
}

TEST(OmmReader, MeanMotionZeroIsRefused) {
  EXPECT_EQ(omm_error(kvn, replaced(kKvn, "15.72125391 [rev/day]", "0 [rev/day]")).keyword(), "MEAN_MOTION");
  EXPECT_EQ(omm_error(json, replaced(kJson, "15.72125391", "0")).keyword(), "MEAN_MOTION");
  EXPECT_EQ(omm_error(xml, replaced(kXml, ">15.72125391<", ">-1<")).keyword(), "MEAN_MOTION");
}

TEST(OmmReader, UnparsableNumbersAndEpochs) {
  const OmmParseError k = omm_error(kvn, replaced(kKvn, "INCLINATION = 51.6416", "INCLINATION = 51.6x16"));
  EXPECT_EQ(k.keyword(), "INCLINATION");
  EXPECT_EQ(k.line(), 16);
  EXPECT_EQ(omm_error(xml, replaced(kXml, "<BSTAR>-.11606E-4", "<BSTAR>abc")).keyword(), "BSTAR");
  EXPECT_EQ(omm_error(json, replaced(kJson, "\"2008-09-20T12:25:40.104192\"", "\"2008-13-20T12:25:40\"")).keyword(),
            "EPOCH");
  EXPECT_EQ(omm_error(json, replaced(kJson, "-2.182e-5", "true")).keyword(), "MEAN_MOTION_DOT");  // missing
}

TEST(OmmReader, StructureErrors) {
  EXPECT_EQ(omm_error(kvn, replaced(kKvn, "ORIGINATOR = 18 SPCS", "ORIGINATOR = A\nORIGINATOR = B")).keyword(),
            "ORIGINATOR");
  EXPECT_EQ(omm_error(kvn, replaced(kKvn, "BSTAR = -.11606E-4\n", "")).keyword(), "BSTAR");
  EXPECT_EQ(omm_error(kvn, replaced(kKvn, "NORAD_CAT_ID", "NORAD_CAT_IDX")).keyword(), "NORAD_CAT_IDX");
  EXPECT_EQ(omm_error(kvn, replaced(kKvn, "CCSDS_OMM_VERS = 2.0\n", "")).keyword(), "COMMENT");
  EXPECT_EQ(omm_error(kvn, replaced(kKvn, "REF_FRAME = TEME", "REF_FRAME = GCRF")).keyword(), "REF_FRAME");
  EXPECT_EQ(omm_error(kvn, replaced(kKvn, "= SGP4", "= SGP4-XP")).keyword(), "MEAN_ELEMENT_THEORY");
  EXPECT_EQ(omm_error(kvn, replaced(kKvn, "TIME_SYSTEM = UTC", "TIME_SYSTEM = TAI")).keyword(), "TIME_SYSTEM");
  EXPECT_EQ(omm_error(xml, replaced(kXml, " version=\"2.0\"", "")).keyword(), "CCSDS_OMM_VERS");
  EXPECT_THROW(parse_omm_xml(replaced(kXml, "</tleParameters>", "</tleParams>")), ParseError);
  EXPECT_THROW(parse_omm_json("{\"OBJECT_NAME\": \"X\", \"OBJECT_NAME\": \"Y\"}"), ParseError);
  EXPECT_THROW(parse_omm_json("42"), OmmParseError);
}

TEST(OmmReader, EveryTruncationIsAParseError) {
  // Each form cut at every byte: a message or a ParseError (OmmParseError, the XML reader's or the JSON
  // reader's), never another exception or a crash.
  for (const std::string& text : {std::string(kKvn), std::string(kXml), std::string(kJson)}) {
    int refused = 0;
    for (std::size_t n = 0; n < text.size(); ++n) {
      const std::string cut = text.substr(0, n);
      try {
        if (text[0] == 'C') parse_omm_kvn(cut);
        else if (text[0] == '<') parse_omm_xml(cut);
        else parse_omm_json(cut);
      } catch (const ParseError&) {
        ++refused;
      }
    }
    EXPECT_GT(refused, static_cast<int>(text.size()) - 40);
  }
}

}  // namespace
}  // namespace dragfleet::ingest
