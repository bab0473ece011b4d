// dragfleet upload --fleet F --out DIR: the daily upload job. Fetches the command windows in force for the next
// hours, writes one file per satellite of the fleet (also for a satellite with no window: it then stays in low
// drag), fsyncs and renames each into place, and only then acknowledges the commands it wrote, per plan and
// satellite. Run from a systemd timer (README: deploy/dragfleet-upload.timer).
//
// A fleet that uplinks at contacts (settings uplink_at_contacts; GET .../uplink of the plan in force): each file
// names the contact to send at (station, rise, set) and carries under "commands" only what starts at or after the
// end of that upload ("effective"; a window running then is sent from it, marked clipped_at_uplink); the windows
// before it are on board from an earlier upload and listed under "on_board". A satellite no contact reached gets a
// file with no commands to send ("uplink": {"missed": true}): it keeps what it has.
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>

#include "services/cli/cli_common.hpp"
#include "services/cli/cmd_daemon_common.hpp"

namespace dragfleet::cli {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct UploadArgs {
  DaemonOptions daemon;
  std::string fleet, out, format = "json";
  double horizon_h = 48.0;
  bool no_ack = false;
};

astro::Epoch now_utc() {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  const std::time_t whole = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&whole, &tm);
  return astro::Epoch::from_utc(tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min,
                                tm.tm_sec + static_cast<double>(ms % 1000) / 1000.0);
}

std::string compact_stamp(const astro::Epoch& t) {
  std::string s = t.to_iso8601_utc(0);  // YYYY-MM-DDTHH:MM:SSZ
  std::string out;
  for (const char c : s) {
    if (c != '-' && c != ':') out.push_back(c);
  }
  return out;
}

/// Writes the file durably: temporary name, fsync, rename, fsync of the directory.
void write_durably(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".part";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw UsageError("--out: cannot write '" + tmp.string() + "'");
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error("write to '" + tmp.string() + "' failed");
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) throw std::runtime_error("fsync of '" + tmp.string() + "' failed");
  fs::rename(tmp, path);
  const int dir = ::open(path.parent_path().c_str(), O_RDONLY);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

/// The file's halves for one satellite under uplink at contacts: what goes up at the contact, what is on board.
struct UplinkSplit {
  json send = json::array();
  json on_board = json::array();
};

UplinkSplit split_at_uplink(const json& commands, const json& uplink) {
  UplinkSplit out;
  if (uplink.value("missed", false)) {
    out.on_board = commands;
    return out;
  }
  const astro::Epoch effective = astro::Epoch::parse_iso8601(uplink.at("effective").get<std::string>());
  for (const auto& c : commands) {
    const astro::Epoch start = astro::Epoch::parse_iso8601(c.at("start").get<std::string>());
    const astro::Epoch end = astro::Epoch::parse_iso8601(c.at("end").get<std::string>());
    if (end <= effective) {
      out.on_board.push_back(c);
    } else if (start < effective) {
      json clipped = c;
      clipped["start"] = effective.to_iso8601_utc(3);
      clipped["clipped_at_uplink"] = true;
      out.send.push_back(clipped);
    } else {
      out.send.push_back(c);
    }
  }
  return out;
}

void run(const UploadArgs& a) {
  if (a.format != "json" && a.format != "csv") throw UsageError("option --format: json or csv");
  if (!(a.horizon_h > 0.0 && a.horizon_h <= 24.0 * 31.0)) throw UsageError("option --horizon-h: (0, 744] hours");
  const fs::path out_dir(a.out);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) throw UsageError("option --out: '" + a.out + "' is not a directory");
  auto d = connect_daemon(a.daemon);
  const std::string fleet_path = "/api/v1/fleets/" + url_encode(a.fleet);
  const json fleet = expect_success(d.get(fleet_path), "upload: fleet");
  const astro::Epoch from = now_utc();
  const astro::Epoch to = from + a.horizon_h * 3600.0;
  const json schedule = expect_success(
      d.get(fleet_path + "/commands?from=" + url_encode(from.to_iso8601_utc(3)) + "&to=" + url_encode(to.to_iso8601_utc(3))),
      "upload: commands");
  // Uplink at contacts: the plan in force says per satellite at which contact its commands go up.
  json uplinks = json::object();
  if (fleet.value("settings", json::object()).value("uplink_at_contacts", false)) {
    const auto r = d.get(fleet_path + "/uplink");
    if (r.status == 200) uplinks = json::parse(r.body).at("uplink").value("satellites", json::object());
  }
  std::map<std::string, json> by_satellite;
  for (const auto& s : fleet["satellites"]) {
    if (s.value("enabled", true)) by_satellite[s["name"].get<std::string>()] = json::array();
  }
  for (const auto& c : schedule["commands"]) by_satellite[c["satellite"].get<std::string>()].push_back(c);
  json files = json::array();
  std::int64_t acknowledged = 0;
  for (const auto& [satellite, commands] : by_satellite) {
    const fs::path file = out_dir / (a.fleet + "_" + satellite + "_" + compact_stamp(from) + "." + a.format);
    std::string text;
    const json* uplink = uplinks.contains(satellite) ? &uplinks.at(satellite) : nullptr;
    const UplinkSplit split = uplink ? split_at_uplink(commands, *uplink) : UplinkSplit{commands, json::array()};
    if (a.format == "json") {
      json doc = {{"fleet", a.fleet},
                  {"satellite", satellite},
                  {"generated_at", from.to_iso8601_utc(3)},
                  {"from", from.to_iso8601_utc(3)},
                  {"to", to.to_iso8601_utc(3)},
                  {"default_mode", "low_drag"},
                  {"commands", split.send}};
      if (uplink) {
        doc["uplink"] = *uplink;
        doc["on_board"] = split.on_board;
      }
      text = doc.dump(2) + "\n";
    } else {
      text = "satellite,plan_version,command_id,kind,start_utc,end_utc\n";
      for (const auto& c : split.send) {
        text += satellite + "," + std::to_string(c["plan_version"].get<std::int64_t>()) + "," +
                std::to_string(c["id"].get<std::int64_t>()) + "," + c["kind"].get<std::string>() + "," +
                c["start"].get<std::string>() + "," + c["end"].get<std::string>() + "\n";
      }
    }
    write_durably(file, text);
    // Acknowledge only after the file is on disk, per plan version, what was not acknowledged before.
    std::map<std::int64_t, std::vector<std::int64_t>> pending;
    for (const auto& c : split.send) {
      if (c["acknowledged_at"].is_null()) pending[c["plan_version"].get<std::int64_t>()].push_back(c["id"].get<std::int64_t>());
    }
    if (!a.no_ack) {
      for (const auto& [plan, ids] : pending) {
        const json ack = expect_success(
            d.post_json(fleet_path + "/commands/" + std::to_string(plan) + "/ack",
                        json{{"satellite", satellite}, {"command_ids", ids}, {"note", "upload " + file.filename().string()}}
                            .dump()),
            "upload: ack");
        acknowledged += ack["acknowledged"].get<std::int64_t>();
      }
    }
    json entry = {{"satellite", satellite}, {"file", file.string()}, {"commands", split.send.size()}};
    if (uplink) entry["uplink"] = *uplink;
    files.push_back(entry);
  }
  print_json({{"fleet", a.fleet},
              {"from", from.to_iso8601_utc(3)},
              {"to", to.to_iso8601_utc(3)},
              {"files", files},
              {"acknowledged", acknowledged}});
}

}  // namespace

void register_upload(CLI::App& app) {
  auto a = std::make_shared<UploadArgs>();
  CLI::App* sub = app.add_subcommand("upload", "Daily upload job: write the next command windows per satellite, acknowledge");
  sub->add_option("--fleet", a->fleet, "fleet")->required();
  sub->add_option("--out", a->out, "directory for the per-satellite files")->required();
  sub->add_option("--horizon-h", a->horizon_h, "how far ahead [h] (default 48)");
  sub->add_option("--format", a->format, "json (default) or csv");
  sub->add_flag("--no-ack", a->no_ack, "write the files but do not acknowledge");
  add_daemon_options(sub, a->daemon);
  sub->callback([a] { run(*a); });
}

}  // namespace dragfleet::cli
