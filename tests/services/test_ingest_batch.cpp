// From parsed ephemerides to stored ECI/SI states: frame conversion (ITRF -> ECI), the refusal of non-Earth
// centres, unsupported frames, sub-surface, non-orbiting (perigee) or escape-speed values and far-future epochs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "astro/core/constants.hpp"
#include "astro/frames/frames.hpp"
#include "services/ingest/ingest_batch.hpp"
#include "services/ingest/reference_frame.hpp"

namespace {

using namespace dragfleet;
using ingest::batch_from_json;
using ingest::batch_from_oem;
using ingest::parse_oem;
using ingest::parse_state_vectors_json;

std::string read(const std::string& name) {
  std::ifstream in(std::string(DRAGFLEET_TEST_DATA_DIR) + "/oem/" + name, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const astro::Epoch kNow = astro::Epoch::from_utc(2024, 3, 1);

std::string oem(const std::string& frame, const std::string& center, const std::string& line) {
  return "CCSDS_OEM_VERS = 2.0\nCREATION_DATE = 2024-03-01T00:00:00\nORIGINATOR = TEST\nMETA_START\n"
         "OBJECT_NAME = SAT-1\nOBJECT_ID = 2024-001A\nCENTER_NAME = " + center + "\nREF_FRAME = " + frame +
         "\nTIME_SYSTEM = UTC\nSTART_TIME = 2024-02-29T00:00:00\nSTOP_TIME = 2024-03-01T00:00:00\nMETA_STOP\n" +
         line + "\n";
}

// The real LEO sample (Earth, ICRF) is accepted whole: 361 states, ECI = the file's values in metres.
TEST(IngestBatch, RealLeoEphemerisIsAccepted) {
  const auto msg = parse_oem(read("bradsease_real_LEO_10s.oem"));
  const auto batch = batch_from_oem(msg, {}, kNow);
  EXPECT_EQ(batch.vectors.size(), 361u);
  EXPECT_TRUE(batch.rejections.empty());
  EXPECT_DOUBLE_EQ(batch.vectors[0].r_eci_m.x(), -4.706641952872011e+03 * 1000.0);
  EXPECT_EQ(batch.vectors[0].where, "line 24");
}

// Mars-centred conformance samples are valid OEM but not Earth orbits: every state refused, naming CENTER_NAME.
TEST(IngestBatch, NonEarthCentreIsRefused) {
  const auto batch = batch_from_oem(parse_oem(read("bradsease_v2_0_valid_sample01.oem")), {}, kNow);
  EXPECT_TRUE(batch.vectors.empty());
  ASSERT_EQ(batch.rejections.size(), 3u);
  EXPECT_NE(batch.rejections[0].reason.find("CENTER_NAME"), std::string::npos);
}

// ITRF: a point at rest on the rotating Earth (v_ecef = 0) moves in ECI at omega x r, speed omega * rho with rho
// the distance from the pole (closed form); the radius and z are unchanged by a rotation about the pole.
TEST(IngestBatch, ItrfIsRotatedToEci) {
  // A point at rest on the rotating Earth does not orbit (its perigee is deep inside the Earth): refused with the
  // default limits, so this frame check lowers the altitude limit that the perigee check also uses.
  const std::string at_rest = oem("ITRF", "EARTH", "2024-03-01T00:00:00 4000 3000 4500 0 0 0");
  const auto refused = batch_from_oem(parse_oem(at_rest), {}, kNow);
  ASSERT_EQ(refused.rejections.size(), 1u);
  EXPECT_NE(refused.rejections[0].reason.find("perigee"), std::string::npos) << refused.rejections[0].reason;
  ingest::StateLimits frames_only;
  frames_only.min_altitude_m = -astro::constants::kEarthRadius;
  const auto batch = batch_from_oem(parse_oem(at_rest), frames_only, kNow);
  // Zero velocity is below escape speed; the point is 6726 km from the centre.
  ASSERT_EQ(batch.vectors.size(), 1u);
  const auto& v = batch.vectors[0];
  EXPECT_NEAR(v.r_eci_m.norm(), std::sqrt(4000.0 * 4000 + 3000 * 3000 + 4500 * 4500) * 1000.0, 1e-6);
  // The pole of date is within 0.4 deg of the GCRF z axis (precession since J2000).
  EXPECT_NEAR(v.r_eci_m.z(), 4500e3, 0.007 * 6726e3);
  EXPECT_NEAR(v.v_eci_m_s.norm(), 7.292115146706979e-5 * 5000e3, 1e-3);
  EXPECT_NEAR(v.v_eci_m_s.z(), 0.0, 0.007 * 365.0);
  // And it is the inverse of astro::eci_to_ecef_position (independent direction of the same transform).
  const astro::Vec3 back = astro::eci_to_ecef_position(v.r_eci_m, v.epoch, *astro::EarthOrientation::standard());
  EXPECT_NEAR((back - astro::Vec3(4000e3, 3000e3, 4500e3)).norm(), 0.0, 1e-6);
  EXPECT_EQ(v.source_frame, "ITRF");
}

TEST(IngestBatch, ImplausibleStatesAreRefusedWithTheReason) {
  auto reason = [](const std::string& frame, const std::string& line) {
    const auto b = batch_from_oem(parse_oem(oem(frame, "EARTH", line)), {}, kNow);
    return b.rejections.empty() ? std::string("(accepted)") : b.rejections[0].reason;
  };
  EXPECT_NE(reason("GCRF", "2024-03-01T00:00:00 6000 0 0 0 7.6 0").find("minimum altitude"), std::string::npos);
  EXPECT_NE(reason("GCRF", "2024-03-01T00:00:00 6878137 0 0 0 7.6 0").find("not an Earth orbit"), std::string::npos);
  EXPECT_NE(reason("GCRF", "2024-03-01T00:00:00 6878 0 0 0 7600 0").find("escape speed"), std::string::npos);
  EXPECT_NE(reason("RTN", "2024-03-01T00:00:00 6878 0 0 0 7.6 0").find("REF_FRAME"), std::string::npos);
  EXPECT_EQ(reason("TEME", "2024-03-01T00:00:00 6878 0 0 0 7.6 0"), "(accepted)");
  EXPECT_EQ(reason("EME2000", "2024-03-01T00:00:00 6878 0 0 0 7.6 0"), "(accepted)");
}

// A state must orbit: zero velocity, 7.6 m/s (km/s under an m/s key) or a perigee inside the atmosphere is
// refused with the perigee named (the velocity that was accepted with 201 and then failed the fleet's cycle in
// NRLMSISE-00 at -15.7 km); an eccentric orbit with its perigee above the limit is accepted.
TEST(IngestBatch, StatesThatDoNotOrbitAreRefused) {
  auto reason = [](const std::string& r_km, const std::string& v) {
    const auto doc = parse_state_vectors_json(R"({"frame":"GCRF","states":[{"satellite":"a","epoch":"2024-02-29T00:00:00Z",)"
                                              R"("r_km":)" + r_km + "," + v + "}]}");
    const auto b = batch_from_json(doc, {}, kNow);
    return b.rejections.empty() ? std::string("(accepted)") : b.rejections[0].reason;
  };
  const double mu = astro::constants::kMuEarth, re = astro::constants::kEarthRadius;
  auto apogee_speed_km_s = [&](double apogee_alt_m, double perigee_alt_m) {
    const double ra = re + apogee_alt_m, rp = re + perigee_alt_m, a = 0.5 * (ra + rp);
    return std::sqrt(mu * (2.0 / ra - 1.0 / a)) / 1000.0;
  };
  std::string r = std::to_string((re + 500e3) / 1000.0);
  r = "[" + r + ",0,0]";  // (in two steps: GCC 12 -Wrestrict false positive on "[" + string)
  EXPECT_NE(reason(r, R"("v_km_s":[0,0,0])").find("perigee"), std::string::npos);
  EXPECT_NE(reason(r, R"("v_m_s":[0,7.6,0])").find("perigee"), std::string::npos);
  EXPECT_NE(reason(r, R"("v_km_s":[0,0.0076,0])").find("below the minimum altitude"), std::string::npos);
  EXPECT_NE(reason(r, "\"v_km_s\":[0," + std::to_string(apogee_speed_km_s(500e3, 80e3)) + ",0]").find("perigee"),
            std::string::npos);
  EXPECT_EQ(reason(r, "\"v_km_s\":[0," + std::to_string(apogee_speed_km_s(500e3, 150e3)) + ",0]"), "(accepted)");
  EXPECT_EQ(reason(r, R"("v_km_s":[0,1.0,7.54])"), "(accepted)");
  // The check itself, as the daemon's cycle calls it on stored OD.
  EXPECT_TRUE(ingest::implausible_state(astro::Vec3(re + 500e3, 0, 0), astro::Vec3::Zero(), {}).has_value());
  EXPECT_FALSE(ingest::implausible_state(astro::Vec3(re + 500e3, 0, 0), astro::Vec3(0, 7612.0, 0), {}).has_value());
}

TEST(IngestBatch, FutureLimit) {
  ingest::StateLimits limits;
  limits.max_future_s = 3600.0;
  const auto doc = parse_state_vectors_json(R"({"frame":"GCRF","states":[
      {"satellite":"a","epoch":"2024-03-01T00:30:00Z","r_km":[6878,0,0],"v_km_s":[0,7.6,0]},
      {"satellite":"a","epoch":"2024-03-01T02:00:00Z","r_km":[6878,0,0],"v_km_s":[0,7.6,0]}]})");
  const auto batch = batch_from_json(doc, limits, kNow);
  EXPECT_EQ(batch.vectors.size(), 1u);
  ASSERT_EQ(batch.rejections.size(), 1u);
  EXPECT_EQ(batch.rejections[0].where, "/states/1");
  EXPECT_NE(batch.rejections[0].reason.find("after the server's clock"), std::string::npos);
}

TEST(IngestBatch, JsonEpochsMustIncreasePerSatellite) {
  const auto doc = parse_state_vectors_json(R"({"frame":"GCRF","states":[
      {"satellite":"a","epoch":"2024-02-29T01:00:00Z","r_km":[6878,0,0],"v_km_s":[0,7.6,0]},
      {"satellite":"b","epoch":"2024-02-29T00:00:00Z","r_km":[6878,0,0],"v_km_s":[0,7.6,0]},
      {"satellite":"a","epoch":"2024-02-29T00:00:00Z","r_km":[6878,0,0],"v_km_s":[0,7.6,0]}]})");
  const auto batch = batch_from_json(doc, {}, kNow);
  EXPECT_EQ(batch.vectors.size(), 2u);
  ASSERT_EQ(batch.rejections.size(), 1u);
  EXPECT_EQ(batch.rejections[0].where, "/states/2");
}

TEST(IngestBatch, FrameNames) {
  using astro::Frame;
  using ingest::classify_frame;
  EXPECT_EQ(classify_frame("EME2000"), Frame::kEme2000);
  EXPECT_EQ(classify_frame("GCRF"), Frame::kGcrf);
  EXPECT_EQ(classify_frame("ICRF"), Frame::kGcrf);
  EXPECT_EQ(classify_frame("ITRF2014"), Frame::kItrf);
  EXPECT_EQ(classify_frame("ITRF-93"), Frame::kItrf);
  EXPECT_EQ(classify_frame("TEME"), Frame::kTeme);
  EXPECT_EQ(classify_frame("TOD"), Frame::kTod);
  EXPECT_FALSE(classify_frame("RTN").has_value());
  EXPECT_FALSE(classify_frame("ITRF20XX").has_value());
}

}  // namespace

namespace {

// Issue 22: a covariance in an Earth-fixed frame is stored rotated to GCRF like its states (C' = J C J^T with the
// state transform's Jacobian): the position block's trace is invariant, the velocity block picks up omega x r terms,
// and the stored frame says GCRF. One in a local orbital frame (RTN) is kept as given.
TEST(IngestBatch, CovariancesAreRotatedWithTheirStates) {
  const auto with_cov = [](const std::string& cov_frame) {
    return oem("ITRF", "EARTH", "2024-03-01T00:00:00 4000 3000 4500 -5 4 1") +
           "COVARIANCE_START\nEPOCH = 2024-03-01T00:00:00\nCOV_REF_FRAME = " + cov_frame +
           "\n1.0e-2\n0 4.0e-2\n0 0 9.0e-2\n0 0 0 1.0e-6\n0 0 0 0 1.0e-6\n0 0 0 0 0 1.0e-6\nCOVARIANCE_STOP\n";
  };
  const auto batch = batch_from_oem(parse_oem(with_cov("ITRF")), {}, kNow);
  ASSERT_EQ(batch.covariances.size(), 1u) << (batch.rejections.empty() ? "" : batch.rejections[0].reason);
  const auto& c = batch.covariances[0];
  EXPECT_EQ(c.frame, "GCRF");
  // lower triangle row-major: (0,0)=0, (1,1)=2, (2,2)=5 [m^2]; the file is in km^2.
  EXPECT_NEAR(c.lower_si[0] + c.lower_si[2] + c.lower_si[5], (1.0e-2 + 4.0e-2 + 9.0e-2) * 1e6, 1e-6);
  EXPECT_GT(std::abs(c.lower_si[1]), 1.0);  // the rotation mixes x and y (they differ in variance)
  const auto rtn = batch_from_oem(parse_oem(with_cov("RTN")), {}, kNow);
  ASSERT_EQ(rtn.covariances.size(), 1u);
  EXPECT_EQ(rtn.covariances[0].frame, "RTN");
  EXPECT_DOUBLE_EQ(rtn.covariances[0].lower_si[0], 1.0e-2 * 1e6);
}

}  // namespace

namespace {

// Issue 23: every state says where it came from (state_vectors.od_source, the controller's noise model): JSON
// states are gps unless the document or the state says tle; OEM states are oem, or oem_covariance when their
// segment has a covariance at the same epoch.
TEST(IngestBatch, EachStateCarriesItsOdSource) {
  const auto doc = parse_state_vectors_json(R"({"frame":"GCRF","od_source":"tle","states":[
      {"satellite":"a","epoch":"2024-02-29T00:00:00Z","r_km":[6878,0,0],"v_km_s":[0,7.6,0]},
      {"satellite":"b","epoch":"2024-02-29T00:00:00Z","r_km":[6878,0,0],"v_km_s":[0,7.6,0],"od_source":"gps"}]})");
  const auto batch = batch_from_json(doc, {}, kNow);
  ASSERT_EQ(batch.vectors.size(), 2u);
  EXPECT_EQ(batch.vectors[0].od_source, "tle");
  EXPECT_EQ(batch.vectors[1].od_source, "gps");
  const auto plain = batch_from_json(parse_state_vectors_json(R"({"frame":"GCRF","states":[
      {"satellite":"a","epoch":"2024-02-29T00:00:00Z","r_km":[6878,0,0],"v_km_s":[0,7.6,0]}]})"), {}, kNow);
  EXPECT_EQ(plain.vectors.at(0).od_source, "gps");
  try {
    parse_state_vectors_json(R"({"frame":"GCRF","states":[{"satellite":"a","epoch":"2024-02-29T00:00:00Z",
        "r_km":[6878,0,0],"v_km_s":[0,7.6,0],"od_source":"sp3"}]})");
    ADD_FAILURE() << "od_source sp3 accepted";
  } catch (const ingest::StateVectorFormatError& e) {
    EXPECT_EQ(e.pointer(), "/states/0/od_source");
  }
  const std::string two = oem("GCRF", "EARTH", "2024-02-29T23:59:00 6878 0 0 0 7.6 0\n"
                                               "2024-03-01T00:00:00 6878 0 0 0 7.6 0") +
                          "COVARIANCE_START\nEPOCH = 2024-03-01T00:00:00\n1\n0 1\n0 0 1\n0 0 0 1\n0 0 0 0 1\n"
                          "0 0 0 0 0 1\nCOVARIANCE_STOP\n";
  const auto from_oem = batch_from_oem(parse_oem(two), {}, kNow);
  ASSERT_EQ(from_oem.vectors.size(), 2u);
  EXPECT_EQ(from_oem.vectors[0].od_source, "oem");
  EXPECT_EQ(from_oem.vectors[1].od_source, "oem_covariance");
}

}  // namespace
