// The dragfleet CLI's daemon subcommands against the real dragfleetd (both binaries as child processes, loopback,
// temporary database): post-oem, fleet, commands --csv, and the daily upload job (one file per satellite, then the
// acknowledgement; a second run acknowledges nothing new). Label "integration".
#include <gtest/gtest.h>

#include <ctime>
#include <filesystem>
#include <fstream>

#include "daemon_process.hpp"
#include "integration_support.hpp"

namespace {

using namespace dragfleet;
using namespace dragfleet::testing;
using nlohmann::json;

astro::Epoch now_ms() {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::system_clock::now().time_since_epoch()).count();
  const std::time_t whole = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&whole, &tm);
  return astro::Epoch::from_utc(tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min,
                                tm.tm_sec + static_cast<double>(ms % 1000) / 1000.0);
}

/// Runs the CLI; returns (exit code, stdout).
std::pair<int, std::string> cli(const std::string& args) {
  return run_with_status(std::string(DRAGFLEET_CLI_PATH) + " " + args + " 2>/dev/null");
}

TEST(CliAgainstDaemon, PostOemFleetCommandsAndTheUploadJob) {
  TempDir dir;
  const std::string db = dir.file("d.db");
  const std::string op = create_token(db, "operator");
  const std::string uploader = create_token(db, "uploader");
  DaemonProcess daemon(db, dir.path().string(), {"--test-double-runners"});
  daemon.start();
  const std::string url = "--url http://127.0.0.1:" + std::to_string(daemon.port());
  const std::string as_op = url + " --token " + op;

  EXPECT_EQ(cli("fleet create demo --method phasing " + as_op).first, 0);
  for (const std::string s : {"s1", "s2", "s3"}) {
    const std::string map = s == "s1" ? " --oem-object-id 2024-001A" : s == "s2" ? " --oem-object-name SAT-B" : "";
    EXPECT_EQ(cli("fleet satellite demo " + s + " --mass-kg 5 --bc-low-kg-m2 50 --bc-high-kg-m2 15" + map + " " + as_op).first, 0);
  }
  const astro::Epoch now = now_ms();
  const std::string oem_file = dir.file("od.oem");
  std::ofstream(oem_file) << leo_oem(now - 7200.0, 5);
  auto [rc, out] = cli("post-oem " + oem_file + " " + as_op);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(json::parse(out)["accepted"], 10);
  // A refused file is the user's mistake: exit code 2, nothing stored.
  const std::string bad_file = dir.file("bad.oem");
  std::ofstream(bad_file) << "CCSDS_OEM_VERS = 2.0\nORIGINATOR = X\n";
  EXPECT_EQ(cli("post-oem " + bad_file + " " + as_op).first, 2);
  // Without a token: exit code 2 too.
  EXPECT_EQ(cli("fleet list " + url).first, 2);

  std::tie(rc, out) = cli("fleet cycle demo --wait " + as_op);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(json::parse(out)["result"]["plan_version"], 1);

  std::tie(rc, out) = cli("commands --fleet demo --from " + (now - 60.0).to_iso8601_utc(3) + " --to " +
                          (now + 2 * 86400.0).to_iso8601_utc(3) + " --csv " + url + " --token " + uploader);
  ASSERT_EQ(rc, 0);
  EXPECT_EQ(out.rfind("fleet,satellite,plan_version", 0), 0u);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 5);  // header + s2's 4 windows (s1 is the reference)

  // The upload job: one file per satellite, then the acknowledgement.
  const std::string spool = dir.file("uplink");
  std::tie(rc, out) = cli("upload --fleet demo --out " + spool + " " + url + " --token " + uploader);
  ASSERT_EQ(rc, 0) << out;
  const json summary = json::parse(out);
  EXPECT_EQ(summary["files"].size(), 3u);
  EXPECT_EQ(summary["acknowledged"], 4);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(spool)) {
    ++files;
    std::ifstream in(entry.path());
    const json doc = json::parse(in);
    EXPECT_EQ(doc["default_mode"], "low_drag");
    EXPECT_EQ(doc["commands"].size(), doc["satellite"] == "s2" ? 4u : 0u) << entry.path();
  }
  EXPECT_EQ(files, 3u);
  std::tie(rc, out) = cli("upload --fleet demo --out " + spool + " " + url + " --token " + uploader);
  ASSERT_EQ(rc, 0);
  EXPECT_EQ(json::parse(out)["acknowledged"], 0);
  std::tie(rc, out) = cli("fleet show demo " + as_op);
  EXPECT_EQ(json::parse(out)["plan_in_force"]["version"], 1);
}

}  // namespace
