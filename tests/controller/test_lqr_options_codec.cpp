// The LQR options codec (controller/lqr_options_codec.hpp): the one JSON <-> LqrCycleOptions mapping of an lqr
// fleet's settings, the LQR scenario's controller block and `simulate --against`. Round trip over every key (a
// non-default value for each), each key changing the encoding, the fixed point of decode(encode(.)), and strict
// refusals that name the key's path. The blackout keys (issue 24) are the phasing codec's, read by the shared
// controller/blackout_options_codec.hpp inside "lqr": the same round trip and refusals apply there.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "astro/core/constants.hpp"
#include "controller/lqr_options_codec.hpp"

namespace dragfleet::controller {
namespace {

using nlohmann::json;

/// Every option away from its default (and every optional present).
LqrCycleOptions non_default() {
  LqrCycleOptions o;
  o.s1_m2 = 0.05;
  o.s2_m2 = 0.02;
  o.cd_nominal = 2.4;
  o.weights.q1_tilde = 1e-17;
  o.weights.q2_tilde = 3e-17;
  o.densities = command_gen::lqr::NominalDensities{1.3e-12, 1.2e-12};
  o.a0_m = 6790123.456;
  o.inclination_rad = 0.3;
  o.relative_angle = LqrRelativeAngle::kRelativeMeanLongitude;
  o.step_s = 300.0;
  o.horizon_s = 2.5 * 86400.0;
  o.settle_radius_normalised = 0.05;
  o.max_od_age_s = 1.5 * 86400.0;
  o.estimate_density = true;
  o.density_estimate_gain = 0.25;
  o.blackouts.rules = {BlackoutRule::kNoHighDragInEclipse};
  o.blackouts.near_contact_s = 600.0;
  o.blackouts.windows = {{"target", astro::Epoch::from_utc(2010, 1, 12, 0, 0, 0.0), astro::Epoch::from_utc(2010, 1, 12, 1, 30, 0.5)}};
  o.blackouts.span_s = 24.0 * 3600.0;
  o.blackouts.sample_step_s = 30.0;
  return o;
}

void expect_refused(const json& settings, const std::string& text, const std::string& path) {
  try {
    (void)decode_lqr_options(settings, "fleet settings");
    FAIL() << "accepted: " << settings.dump();
  } catch (const OptionsError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "message '" << e.what() << "' lacks " << text;
    EXPECT_EQ(e.path(), path) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("fleet settings: ", 0), 0u) << e.what();
  }
}

TEST(LqrOptionsCodec, AnEmptyDocumentIsTheDefaults) {
  const LqrCycleOptions d;
  EXPECT_EQ(encode_lqr_options(decode_lqr_options(json::object())), encode_lqr_options(d));
  EXPECT_EQ(encode_lqr_options(decode_lqr_options({{"lqr", json::object()}})), encode_lqr_options(d));
  const LqrCycleOptions o = decode_lqr_options(json::object());
  EXPECT_FALSE(o.densities.has_value());  // the daemon then averages NRLMSISE-00 over the orbits
  EXPECT_FALSE(o.a0_m.has_value());
  EXPECT_FALSE(o.inclination_rad.has_value());
  EXPECT_EQ(o.step_s, 600.0);
  EXPECT_EQ(o.horizon_s, 86400.0);
  EXPECT_EQ(o.max_od_age_s, 3.0 * 86400.0);
  EXPECT_FALSE(o.estimate_density);
}

TEST(LqrOptionsCodec, RoundTripOverEveryKeyIsExact) {
  const LqrCycleOptions x = non_default();
  const json e = encode_lqr_options(x);
  const LqrCycleOptions y = decode_lqr_options(e);
  EXPECT_EQ(encode_lqr_options(y), e) << encode_lqr_options(y).dump() << "\n" << e.dump();
  // Through text as the daemon stores it.
  EXPECT_EQ(encode_lqr_options(decode_lqr_options(json::parse(e.dump()))), e);
  // Values without a unit conversion come back bit for bit; the converted ones to an ulp, and the decoded options
  // are a fixed point (what the simulator runs in process is what the daemon decodes).
  EXPECT_EQ(y.s1_m2, x.s1_m2);
  EXPECT_EQ(y.s2_m2, x.s2_m2);
  EXPECT_EQ(y.cd_nominal, x.cd_nominal);
  EXPECT_EQ(y.weights.q1_tilde, x.weights.q1_tilde);
  EXPECT_EQ(y.weights.q2_tilde, x.weights.q2_tilde);
  EXPECT_EQ(y.densities->rho_chaser_kg_m3, x.densities->rho_chaser_kg_m3);
  EXPECT_EQ(y.densities->rho_target_kg_m3, x.densities->rho_target_kg_m3);
  EXPECT_NEAR(*y.a0_m, *x.a0_m, 1e-9);
  EXPECT_NEAR(*y.inclination_rad, *x.inclination_rad, 1e-15);
  EXPECT_EQ(y.relative_angle, x.relative_angle);
  EXPECT_EQ(y.step_s, x.step_s);
  EXPECT_NEAR(y.horizon_s, x.horizon_s, 1e-9);
  EXPECT_EQ(y.settle_radius_normalised, x.settle_radius_normalised);
  EXPECT_NEAR(y.max_od_age_s, x.max_od_age_s, 1e-9);
  EXPECT_EQ(y.estimate_density, x.estimate_density);
  EXPECT_EQ(y.density_estimate_gain, x.density_estimate_gain);
  EXPECT_EQ(y.blackouts.rules, x.blackouts.rules);
  EXPECT_EQ(y.blackouts.near_contact_s, x.blackouts.near_contact_s);
  EXPECT_EQ(y.blackouts.windows, x.blackouts.windows);
  EXPECT_EQ(y.blackouts.span_s, x.blackouts.span_s);
  EXPECT_EQ(y.blackouts.sample_step_s, x.blackouts.sample_step_s);
  const LqrCycleOptions z = decode_lqr_options(encode_lqr_options(y));
  EXPECT_EQ(*z.a0_m, *y.a0_m);
  EXPECT_EQ(*z.inclination_rad, *y.inclination_rad);
  EXPECT_EQ(z.horizon_s, y.horizon_s);
  EXPECT_EQ(z.max_od_age_s, y.max_od_age_s);
}

TEST(LqrOptionsCodec, EveryKeyChangesTheEncoding) {
  const json base = encode_lqr_options(non_default());
  // A second valid value for every member (the list must cover every key the encoder writes).
  const std::map<std::string, json> other = {
      {"s1_m2", 0.07},         {"s2_m2", 0.01},
      {"cd", 2.2},             {"q1", 5e-17},
      {"q2", 5e-17},           {"rho_chaser_kg_m3", 1.1e-12},
      {"rho_target_kg_m3", 1.0e-12}, {"a0_km", 6800.0},
      {"inclination_deg", 97.0},     {"relative_angle", "argument_of_latitude"},
      {"step_s", 600.0},       {"horizon_days", 1.0},
      {"settle_radius", 0.02}, {"estimate_density", false},
      {"density_estimate_gain", 1.0},
      {"blackout_rules", json::array({"no_high_drag_in_sunlight"})},
      {"no_high_drag_near_contact_min", 0.0},
      {"blackout_windows", json::array()},
      {"blackout_span_hours", 48.0},
      {"blackout_sample_step_s", 60.0}};
  std::set<std::string> covered;
  for (const auto& [key, value] : base.at("lqr").items()) {
    ASSERT_TRUE(other.count(key)) << "no test value for lqr." << key;
    covered.insert(key);
    json doc = base;
    ASSERT_NE(doc["lqr"][key], other.at(key)) << key;
    doc["lqr"][key] = other.at(key);
    const json encoded = encode_lqr_options(decode_lqr_options(doc));
    EXPECT_NE(encoded, base) << key;
    EXPECT_EQ(encoded.at("lqr").at(key), other.at(key)) << key;
  }
  EXPECT_EQ(covered.size(), other.size());
  json doc = base;
  doc["max_od_age_days"] = 3.0;
  EXPECT_EQ(encode_lqr_options(decode_lqr_options(doc)).at("max_od_age_days"), 3.0);
  EXPECT_EQ(base.size(), 2u);  // max_od_age_days and lqr: nothing else at the top
  // The optional members are written only when set.
  const json defaults = encode_lqr_options(LqrCycleOptions{}).at("lqr");
  for (const char* k : {"rho_chaser_kg_m3", "rho_target_kg_m3", "a0_km", "inclination_deg"}) {
    EXPECT_FALSE(defaults.contains(k)) << k;
  }
}

TEST(LqrOptionsCodec, RefusesUnknownAndMistypedKeysWithTheirPath) {
  expect_refused({{"lqr", {{"q1", "5e-17"}}}}, "'lqr.q1' must be a number", "lqr.q1");
  expect_refused({{"lqr", {{"q3", 1e-17}}}}, "'lqr.q3' is not a known key", "lqr.q3");
  expect_refused({{"horizon_days", 250}}, "'horizon_days' is not a known key", "horizon_days");  // a phasing key
  expect_refused({{"lqr", 5}}, "'lqr' must be an object", "lqr");
  expect_refused({{"lqr", {{"q1", 0.0}}}}, "'lqr.q1' must be in (0, 1]", "lqr.q1");
  expect_refused({{"lqr", {{"step_s", 0.5}}}}, "'lqr.step_s' must be in", "lqr.step_s");
  expect_refused({{"lqr", {{"horizon_days", 0}}}}, "'lqr.horizon_days' must be in", "lqr.horizon_days");
  expect_refused({{"lqr", {{"relative_angle", "longitude"}}}}, "'lqr.relative_angle' must be one of", "lqr.relative_angle");
  expect_refused({{"lqr", {{"estimate_density", 1}}}}, "'lqr.estimate_density' must be true or false",
                 "lqr.estimate_density");
  expect_refused({{"lqr", {{"rho_chaser_kg_m3", 1e-12}}}}, "'lqr.rho_target_kg_m3' is required", "lqr.rho_target_kg_m3");
  expect_refused({{"lqr", {{"s2_m2", 0.08}}}}, "S2 <= S1", "lqr.s2_m2");
  expect_refused({{"lqr", {{"a0_km", 6000}}}}, "'lqr.a0_km' must be in", "lqr.a0_km");
  expect_refused({{"max_od_age_days", "3"}}, "'max_od_age_days' must be a number", "max_od_age_days");
  expect_refused(json::array(), "'<document>' must be an object", "<document>");
}

TEST(LqrOptionsCodec, RefusesBadBlackoutKeysWithTheirPath) {
  const json window = {{"satellite", "chaser"}, {"start", "2010-01-12T00:00:00Z"}, {"end", "2010-01-12T01:00:00Z"}};
  EXPECT_NO_THROW(decode_lqr_options({{"lqr", {{"blackout_windows", json::array({window})}}}}));
  expect_refused({{"lqr", {{"blackout_rules", json::array({"no_drag_ever"})}}}}, "is not one of", "lqr.blackout_rules");
  expect_refused({{"lqr", {{"blackout_rules", "no_high_drag_in_eclipse"}}}}, "must be an array", "lqr.blackout_rules");
  expect_refused({{"lqr", {{"blackout_rules", json::array({"no_high_drag_in_eclipse", "no_high_drag_in_eclipse"})}}}},
                 "twice", "lqr.blackout_rules");
  expect_refused({{"lqr", {{"no_high_drag_near_contact_min", -1.0}}}}, "must be in", "lqr.no_high_drag_near_contact_min");
  expect_refused({{"lqr", {{"blackout_span_hours", 0.5}}}}, "must be in", "lqr.blackout_span_hours");
  expect_refused({{"lqr", {{"blackout_sample_step_s", 5.0}}}}, "must be in", "lqr.blackout_sample_step_s");
  json w = window;
  w["end"] = "2010-01-11T23:00:00Z";
  expect_refused({{"lqr", {{"blackout_windows", json::array({w})}}}}, "must be after start", "lqr.blackout_windows[0].end");
  w = window;
  w["start"] = "tomorrow";
  expect_refused({{"lqr", {{"blackout_windows", json::array({window, w})}}}}, "is not an ISO-8601 UTC time",
                 "lqr.blackout_windows[1].start");
  w = window;
  w["colour"] = "grey";
  expect_refused({{"lqr", {{"blackout_windows", json::array({w})}}}}, "is not a known key", "lqr.blackout_windows[0].colour");
  w = window;
  w.erase("satellite");
  expect_refused({{"lqr", {{"blackout_windows", json::array({w})}}}}, "required", "lqr.blackout_windows[0].satellite");
  // Outside "lqr" the keys are unknown (an lqr fleet's settings hold max_od_age_days and lqr only).
  expect_refused({{"blackout_rules", json::array({"no_high_drag_in_eclipse"})}}, "is not a known key", "blackout_rules");
}

TEST(LqrOptionsCodec, TheLqrMembersReadThroughACallersReader) {
  // The scenario's controller block: the caller's defaults stay where the block is silent, the caller reads its
  // own members with the same reader, and finish() refuses what neither knows.
  const json block = {{"q1", 2e-17}, {"cycle_interval_s", 86400.0}};
  JsonObjectReader r(block, "controller", "case.json");
  LqrCycleOptions o;
  o.s1_m2 = 0.08;
  read_lqr_controller_members(r, o);
  EXPECT_EQ(r.number("cycle_interval_s", 0.0, 1.0, 1e7), 86400.0);
  r.finish();
  EXPECT_EQ(o.s1_m2, 0.08);
  EXPECT_EQ(o.weights.q1_tilde, 2e-17);
  JsonObjectReader strict(block, "controller", "case.json");
  read_lqr_controller_members(strict, o);
  try {
    strict.finish();
    FAIL();
  } catch (const OptionsError& e) {
    EXPECT_EQ(e.path(), "controller.cycle_interval_s");
  }
  EXPECT_EQ(encode_lqr_controller_members(o), encode_lqr_options(o).at("lqr"));
}

}  // namespace
}  // namespace dragfleet::controller
