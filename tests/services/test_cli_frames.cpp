// dragfleet frames (the real CLI binary): a state through ITRF and back, the EOP it used, --no-eop, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "daemon_process.hpp"

namespace {

using nlohmann::json;
using dragfleet::testing::run_with_status;

std::pair<int, json> frames(const std::string& args) {
  auto [rc, out] = run_with_status(std::string(DRAGFLEET_CLI_PATH) + " frames " + args + " 2>/dev/null");
  json doc;
  try {
    doc = json::parse(out);
  } catch (const std::exception&) {
    doc = json{{"unparsed", out}};
  }
  return {rc, doc};
}

std::string csv(const json& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g", v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  return buf;
}

TEST(CliFrames, ItrfAndBackWithTheBundledEop) {
  const std::string epoch = "2016-06-22T03:00:00.000Z";
  const std::string r = "6878137,1000,-2000", v = "10,1074.6,7560";
  auto [rc, itrf] = frames("--from GCRF --to ITRF2014 --epoch " + epoch + " --r-m " + r + " --v-m-s " + v);
  ASSERT_EQ(rc, 0) << itrf.dump();
  EXPECT_EQ(itrf["frame"], "ITRF");
  EXPECT_EQ(itrf["eop"]["from_data"], true);
  EXPECT_NE(itrf["earth_orientation"].get<std::string>().find("finals.all.iau2000.txt"), std::string::npos);
  // 2016-06-22: UT1-UTC of the IERS file, about -0.19 s; polar motion ~0.1-0.5".
  EXPECT_LT(std::abs(itrf["eop"]["ut1_minus_utc_s"].get<double>()), 0.9);
  EXPECT_GT(std::abs(itrf["eop"]["x_pole_arcsec"].get<double>()), 0.0);
  auto [rc2, back] = frames("--from ITRF --to GCRF --epoch " + epoch + " --r-m " + csv(itrf["r_m"]) + " --v-m-s " +
                            csv(itrf["v_m_s"]));
  ASSERT_EQ(rc2, 0);
  EXPECT_NEAR(back["r_m"][0].get<double>(), 6878137.0, 1e-6);
  EXPECT_NEAR(back["r_m"][2].get<double>(), -2000.0, 1e-6);
  EXPECT_NEAR(back["v_m_s"][1].get<double>(), 1074.6, 1e-9);
  // Without EOP: polar motion (~10 m) and UT1-UTC (0.19 s: ~90 m along the equator) are lost.
  auto [rc3, plain] = frames("--from GCRF --to ITRF --no-eop --epoch " + epoch + " --r-m " + r);
  ASSERT_EQ(rc3, 0);
  EXPECT_EQ(plain["eop"]["from_data"], false);
  const double dx = plain["r_m"][0].get<double>() - itrf["r_m"][0].get<double>();
  const double dy = plain["r_m"][1].get<double>() - itrf["r_m"][1].get<double>();
  EXPECT_GT(std::hypot(dx, dy), 10.0);
}

TEST(CliFrames, BadInputIsAUsageError) {
  EXPECT_EQ(frames("--from RTN --to GCRF --epoch 2016-06-22T00:00:00Z --r-m 7e6,0,0").first, 2);
  EXPECT_EQ(frames("--from GCRF --to GCRF --epoch 2016-13-22T00:00:00Z --r-m 7e6,0,0").first, 2);
  EXPECT_EQ(frames("--from GCRF --to ITRF --epoch 2016-06-22T00:00:00Z --r-m 7e6,nan,0").first, 2);
  // Outside the EOP file's span without --no-eop: refused, not silently zero.
  EXPECT_EQ(frames("--from GCRF --to ITRF --epoch 2040-01-01T00:00:00Z --r-m 7e6,0,0").first, 2);
  EXPECT_EQ(frames("--from GCRF --to ITRF --no-eop --epoch 2040-01-01T00:00:00Z --r-m 7e6,0,0").first, 0);
}

}  // namespace
