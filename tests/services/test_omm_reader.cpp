// CCSDS OMM readers (KVN, XML, CelesTrak JSON): issue 23's acceptance - a TLE, an OMM KVN, an OMM XML and an OMM
// JSON of the same object give identical element sets and identical SGP4 states - and the refusals naming the
// keyword (eccentricity >= 1, mean motion 0, an unparsable number, a missing keyword, a keyword given twice).
#include <gtest/gtest.h>

#include "astro/sgp4/sgp4_propagator.hpp"
#include "astro/sgp4/tle.hpp"
#include "services/ingest/omm_reader.hpp"

namespace dragfleet::ingest {
namespace {

using astro::sgp4::GpElementSet;

// The ISS element set of CelesTrak's format description, in the four forms as CelesTrak prints them.
const char* kTle =
    "ISS (ZARYA)\n"
    "1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927\n"
    "2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537\n";

const char* kKvn = R"(CCSDS_OMM_VERS = 2.0
COMMENT GENERATED VIA SPACE-TRACK.ORG API
CREATION_DATE = 2008-09-20T13:00:00
ORIGINATOR = 18 SPCS

OBJECT_NAME = ISS (ZARYA)
OBJECT_ID = 1998-067A
CENTER_NAME = EARTH
REF_FRAME = TEME
TIME_SYSTEM = UTC
MEAN_ELEMENT_THEORY = SGP4

EPOCH = 2008-09-20T12:25:40.104192
MEAN_MOTION = 15.72125391 [rev/day]
ECCENTRICITY = .0006703
INCLINATION = 51.6416 [deg]
RA_OF_ASC_NODE = 247.4627 [deg]
ARG_OF_PERICENTER = 130.5360 [deg]
MEAN_ANOMALY = 325.0288 [deg]

EPHEMERIS_TYPE = 0
CLASSIFICATION_TYPE = U
NORAD_CAT_ID = 25544
ELEMENT_SET_NO = 292
REV_AT_EPOCH = 56353
BSTAR = -.11606E-4
MEAN_MOTION_DOT = -.00002182
MEAN_MOTION_DDOT = 0
)";

const char* kXml = R"(<?xml version="1.0" encoding="UTF-8"?>
<ndm xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://sanaregistry.org/r/ndmxml_unqualified/ndmxml-2.0.0-master-2.0.xsd">
<omm id="CCSDS_OMM_VERS" version="2.0">
<header><CREATION_DATE/><ORIGINATOR/></header>
<body><segment>
<metadata>
  <OBJECT_NAME>ISS (ZARYA)</OBJECT_NAME><OBJECT_ID>1998-067A</OBJECT_ID><CENTER_NAME>EARTH</CENTER_NAME>
  <REF_FRAME>TEME</REF_FRAME><TIME_SYSTEM>UTC</TIME_SYSTEM><MEAN_ELEMENT_THEORY>SGP4</MEAN_ELEMENT_THEORY>
</metadata>
<data>
<!-- mean elements -->
<meanElements><EPOCH>2008-09-20T12:25:40.104192</EPOCH><MEAN_MOTION units="rev/day">15.72125391</MEAN_MOTION>
<ECCENTRICITY>.0006703</ECCENTRICITY><INCLINATION>51.6416</INCLINATION><RA_OF_ASC_NODE>247.4627</RA_OF_ASC_NODE>
<ARG_OF_PERICENTER>130.5360</ARG_OF_PERICENTER><MEAN_ANOMALY>325.0288</MEAN_ANOMALY></meanElements>
<tleParameters><EPHEMERIS_TYPE>0</EPHEMERIS_TYPE><CLASSIFICATION_TYPE>U</CLASSIFICATION_TYPE>
<NORAD_CAT_ID>25544</NORAD_CAT_ID><ELEMENT_SET_NO>292</ELEMENT_SET_NO><REV_AT_EPOCH>56353</REV_AT_EPOCH>
<BSTAR>-.11606E-4</BSTAR><MEAN_MOTION_DOT>-.00002182</MEAN_MOTION_DOT><MEAN_MOTION_DDOT>0</MEAN_MOTION_DDOT>
</tleParameters>
</data>
</segment></body></omm>
</ndm>
)";

const char* kJson = R"json([{"OBJECT_NAME":"ISS (ZARYA)","OBJECT_ID":"1998-067A","EPOCH":"2008-09-20T12:25:40.104192",
"MEAN_MOTION":15.72125391,"ECCENTRICITY":0.0006703,"INCLINATION":51.6416,"RA_OF_ASC_NODE":247.4627,
"ARG_OF_PERICENTER":130.536,"MEAN_ANOMALY":325.0288,"EPHEMERIS_TYPE":0,"CLASSIFICATION_TYPE":"U",
"NORAD_CAT_ID":25544,"ELEMENT_SET_NO":292,"REV_AT_EPOCH":56353,"BSTAR":-1.1606e-5,"MEAN_MOTION_DOT":-2.182e-5,
"MEAN_MOTION_DDOT":0}])json";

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
