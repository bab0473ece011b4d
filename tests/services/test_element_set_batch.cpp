// services/ingest/element_set_batch: the element sets of a body (each with its own text and index) and the OD
// states of one set - SGP4 at the epoch and every step over one orbit, TEME -> GCRF as the ingest rotates every
// TEME state. References: astro::sgp4::Sgp4Propagator and ingest::to_eci called directly (the module must be
// exactly them); the ISS element set of CelesTrak's format description.
#include <gtest/gtest.h>

#include "astro/frames/earth_orientation.hpp"
#include "astro/sgp4/sgp4_propagator.hpp"
#include "services/ingest/element_set_batch.hpp"
#include "services/ingest/reference_frame.hpp"
#include "tests/services/iss_element_set.hpp"

namespace dragfleet::ingest {
namespace {

const std::string& kLine1 = dragfleet::testing::iss::kLine1;  // tests/services/iss_element_set.hpp
const std::string& kLine2 = dragfleet::testing::iss::kLine2;
const astro::Epoch kNow = astro::Epoch::from_utc(2008, 9, 21);

TEST(ElementSetBatch, FormsFollowTheMediaType) {
  EXPECT_EQ(element_set_format("text/plain", kLine1), "tle");
  EXPECT_EQ(element_set_format("text/plain", "\n CCSDS_OMM_VERS = 2.0\n"), "omm_kvn");
  EXPECT_EQ(element_set_format("application/ccsds-omm", ""), "omm_kvn");
  EXPECT_EQ(element_set_format("application/xml", ""), "omm_xml");
  EXPECT_EQ(element_set_format("text/xml", ""), "omm_xml");
  EXPECT_EQ(element_set_format("application/json", ""), "omm_json");
  EXPECT_EQ(element_set_format("application/octet-stream", ""), "");
}

TEST(ElementSetBatch, TleSetsKeepTheirOwnLines) {
  const std::string text = "0 ISS (ZARYA)\r\n" + kLine1 + "\r\n" + kLine2 + "\r\n\r\n" + kLine1 + "\n" + kLine2;
  const auto sets = parse_element_sets(text, "tle");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].raw_text, "0 ISS (ZARYA)\n" + kLine1 + "\n" + kLine2 + "\n");
  EXPECT_EQ(sets[0].first_line, 1);
  EXPECT_EQ(sets[0].elements.object_name, "ISS (ZARYA)");
  EXPECT_EQ(sets[1].raw_text, kLine1 + "\n" + kLine2 + "\n");
  EXPECT_EQ(sets[1].first_line, 5);
  EXPECT_EQ(sets[1].elements.catalog_number, 25544);
  // An error in the second set names it and its text line.
  try {
    parse_element_sets(kLine1 + "\n" + kLine2 + "\n" + kLine1 + "\n" + kLine2.substr(0, 68) + "0\n", "tle");
    ADD_FAILURE() << "wrong checksum accepted";
  } catch (const ElementSetError& e) {
    EXPECT_EQ(e.index(), 1);
    EXPECT_EQ(e.field(), "checksum");
    EXPECT_EQ(e.line(), 4);
  }
}

TEST(ElementSetBatch, EachOmmOfAnNdmKeepsItsOwnElement) {
  const std::string omm = R"(<omm id="CCSDS_OMM_VERS" version="2.0"><header><CREATION_DATE/><ORIGINATOR/></header><body><segment><metadata>
<OBJECT_NAME>ISS (ZARYA)</OBJECT_NAME><OBJECT_ID>1998-067A</OBJECT_ID><CENTER_NAME>EARTH</CENTER_NAME>
<REF_FRAME>TEME</REF_FRAME><TIME_SYSTEM>UTC</TIME_SYSTEM><MEAN_ELEMENT_THEORY>SGP4</MEAN_ELEMENT_THEORY></metadata>
<data><meanElements><EPOCH>EPOCH_HERE</EPOCH><MEAN_MOTION>15.72125391</MEAN_MOTION>
<ECCENTRICITY>.0006703</ECCENTRICITY><INCLINATION>51.6416</INCLINATION><RA_OF_ASC_NODE>247.4627</RA_OF_ASC_NODE>
<ARG_OF_PERICENTER>130.5360</ARG_OF_PERICENTER><MEAN_ANOMALY>325.0288</MEAN_ANOMALY></meanElements>
<tleParameters><NORAD_CAT_ID>25544</NORAD_CAT_ID><BSTAR>-.11606E-4</BSTAR><MEAN_MOTION_DOT>-.00002182</MEAN_MOTION_DOT>
<MEAN_MOTION_DDOT>0</MEAN_MOTION_DDOT></tleParameters></data></segment></body></omm>)";
  auto with_epoch = [&](const std::string& e) {
    std::string s = omm;
    return s.replace(s.find("EPOCH_HERE"), 10, e);
  };
  const std::string a = with_epoch("2008-09-20T12:25:40.104192"), b = with_epoch("2008-09-20T18:00:00");
  const auto sets = parse_element_sets("<?xml version=\"1.0\"?>\n<ndm>\n" + a + "\n" + b + "\n</ndm>\n", "omm_xml");
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].raw_text, a);
  EXPECT_EQ(sets[1].raw_text, b);
  EXPECT_EQ(sets[1].elements.epoch, astro::Epoch::from_utc(2008, 9, 20, 18, 0, 0.0));
}

TEST(ElementSetBatch, StatesAreSgp4OnAGridOverOneOrbitRotatedToGcrf) {
  const auto set = parse_element_sets(kLine1 + "\n" + kLine2 + "\n", "tle").at(0).elements;
  const auto states = element_set_states(set, 0, {600.0}, {}, kNow);
  // Period 1440 / 15.72125391 min = 5495.5 s: 0, 600, ..., 5400 s.
  ASSERT_EQ(states.size(), 10u);
  const astro::sgp4::Sgp4Propagator sgp4(set);
  const auto earth = astro::EarthOrientation::standard();
  for (std::size_t k = 0; k < states.size(); ++k) {
    EXPECT_EQ(states[k].tsince_min, 10.0 * static_cast<double>(k));
    const auto teme = sgp4.propagate_minutes(states[k].tsince_min);
    const EciState gcrf = to_eci(astro::Frame::kTeme, teme.epoch, teme.r_teme_m, teme.v_teme_m_s, *earth);
    EXPECT_EQ(states[k].epoch, teme.epoch);
    EXPECT_EQ(states[k].r_gcrf_m, gcrf.r_eci_m);
    EXPECT_EQ(states[k].v_gcrf_m_s, gcrf.v_eci_m_s);
  }
  EXPECT_EQ(element_set_states(set, 0, {1800.0}, {}, kNow).size(), 4u);  // 0, 30, 60, 90 min
  StateLimits young;
  young.max_element_set_age_s = 3600.0;
  EXPECT_THROW(element_set_states(set, 0, {600.0}, young, kNow), ElementSetError);
}

}  // namespace
}  // namespace dragfleet::ingest
