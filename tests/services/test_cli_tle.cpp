// dragfleet tle propagate (the real CLI binary): SI states of a TLE file against the paper's printed values
// (AIAA 2006-6753 tcppver.out, Vanguard 1), the same from an OMM JSON file, an error code as a status, GCRF as a
// rotation of TEME, and user mistakes exiting 2 with the field named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "daemon_process.hpp"

namespace {

namespace fs = std::filesystem;

class CliTle : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dragfleet_cli_tle_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  std::pair<int, std::string> tle(const std::string& args) {
    return dragfleet::testing::run_with_status(std::string(DRAGFLEET_CLI_PATH) + " tle propagate " + args + " 2>&1");
  }

  fs::path dir_;
};

const char* kVanguard =
    "VANGUARD 1\n"
    "1 00005U 58002B   00179.78495062  .00000023  00000-0  28098-4 0  4753\n"
    "2 00005  34.2682 348.7242 1859667 331.7664  19.3264 10.82419157413667\n";

TEST_F(CliTle, TemeStatesInSiMatchThePrintedValues) {
  const auto [rc, out] = tle("--tle-file " + write("v.tle", kVanguard) + " --minutes 0,2520");
  ASSERT_EQ(rc, 0) << out;
  const auto doc = nlohmann::json::parse(out);
  const auto& states = doc.at("element_sets").at(0).at("states");
  ASSERT_EQ(states.size(), 2u);
  EXPECT_EQ(doc["element_sets"][0]["object_name"], "VANGUARD 1");
  EXPECT_EQ(states[1]["frame"], "TEME");
  EXPECT_EQ(states[1]["status"], "ok");
  EXPECT_EQ(states[1]["tsince_min"], 2520.0);
  EXPECT_EQ(states[1]["epoch"], "2000-06-29T12:50:19.733568Z");
  // tcppver.out at 2520 min: 5579.55640116 -3995.61396789 -1518.82108966 km, 4.767927483 5.123185301 4.276837355.
  const double r[3] = {5579556.40116, -3995613.96789, -1518821.08966};
  const double v[3] = {4767.927483, 5123.185301, 4276.837355};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(states[1]["r_m"][k].get<double>(), r[k], 1e-3);
    EXPECT_NEAR(states[1]["v_m_s"][k].get<double>(), v[k], 1e-6);
  }
}

TEST_F(CliTle, OmmJsonGivesTheSameOutputAsTheTle) {
  const std::string json = R"json([{"OBJECT_NAME":"VANGUARD 1","OBJECT_ID":"1958-002B",
    "EPOCH":"2000-06-27T18:50:19.733568","MEAN_MOTION":10.82419157,"ECCENTRICITY":0.1859667,"INCLINATION":34.2682,
    "RA_OF_ASC_NODE":348.7242,"ARG_OF_PERICENTER":331.7664,"MEAN_ANOMALY":19.3264,"EPHEMERIS_TYPE":0,
    "CLASSIFICATION_TYPE":"U","NORAD_CAT_ID":5,"ELEMENT_SET_NO":475,"REV_AT_EPOCH":41366,"BSTAR":2.8098e-5,
    "MEAN_MOTION_DOT":2.3e-7,"MEAN_MOTION_DDOT":0}])json";
  const auto a = tle("--tle-file " + write("v.tle", kVanguard) + " --minutes 0:1440:360");
  const auto b = tle("--tle-file " + write("v.json", json) + " --minutes 0:1440:360");
  ASSERT_EQ(a.first, 0) << a.second;
  EXPECT_EQ(a.second, b.second);
  EXPECT_EQ(nlohmann::json::parse(a.second)["element_sets"][0]["states"].size(), 5u);
}

TEST_F(CliTle, DecayIsAStatusNotAFailure) {
  // 29141 of the verification set decays before 440 min (code 6).
  const auto [rc, out] = tle("--tle-file " +
                             write("d.tle",
                                   "1 29141U 85108AA  06170.26783845  .99999999  00000-0  13519-0 0   718\n"
                                   "2 29141  82.4288 273.4882 0015848 277.2124  83.9133 15.93343074  6828\n") +
                             " --minutes 420,440");
  ASSERT_EQ(rc, 0) << out;
  const auto states = nlohmann::json::parse(out)["element_sets"][0]["states"];
  EXPECT_EQ(states[0]["status"], "ok");
  EXPECT_EQ(states[1]["status"], "decayed");
  EXPECT_EQ(states[1]["status_code"], 6);
  EXPECT_TRUE(states[1]["r_m"].is_null());
}

TEST_F(CliTle, GcrfIsARotationOfTeme) {
  const std::string file = write("v.tle", kVanguard);
  const auto teme = tle("--tle-file " + file + " --minutes 60");
  const auto gcrf = tle("--tle-file " + file + " --minutes 60 --frame gcrf");
  ASSERT_EQ(teme.first, 0) << teme.second;
  ASSERT_EQ(gcrf.first, 0) << gcrf.second;
  const auto rt = nlohmann::json::parse(teme.second)["element_sets"][0]["states"][0]["r_m"];
  const auto rg = nlohmann::json::parse(gcrf.second)["element_sets"][0]["states"][0];
  EXPECT_EQ(rg["frame"], "GCRF");
  double nt = 0, ng = 0, d = 0;
  for (int k = 0; k < 3; ++k) {
    nt += std::pow(rt[k].get<double>(), 2);
    ng += std::pow(rg["r_m"][k].get<double>(), 2);
    d += std::pow(rt[k].get<double>() - rg["r_m"][k].get<double>(), 2);
  }
  EXPECT_NEAR(std::sqrt(nt), std::sqrt(ng), 1e-6);
  // Precession from J2000 to 2000-06 and nutation: tens of km at 7000+ km, not zero, not a wrong frame.
  EXPECT_GT(std::sqrt(d), 100.0);
  EXPECT_LT(std::sqrt(d), 5.0e4);
}

TEST_F(CliTle, UserMistakesExit2NamingTheField) {
  std::string bad = kVanguard;
  bad[bad.size() - 2] = '8';  // line 2 checksum 7 -> 8
  const auto checksum = tle("--tle-file " + write("bad.tle", bad) + " --minutes 0");
  EXPECT_EQ(checksum.first, 2);
  EXPECT_NE(checksum.second.find("checksum"), std::string::npos) << checksum.second;
  EXPECT_EQ(tle("--tle-file " + write("v.tle", kVanguard) + " --minutes 0 --frame itrf").first, 2);
  EXPECT_EQ(tle("--tle-file " + write("v.tle", kVanguard) + " --minutes 0,x").first, 2);
  EXPECT_EQ(tle("--tle-file /nonexistent.tle --minutes 0").first, 2);
  const auto truncated = tle("--tle-file " + write("t.tle", std::string(kVanguard).substr(0, 120)) + " --minutes 0");
  EXPECT_EQ(truncated.first, 2);
  EXPECT_NE(truncated.second.find("truncated"), std::string::npos) << truncated.second;
}

}  // namespace
