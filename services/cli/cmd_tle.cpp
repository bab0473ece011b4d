// dragfleet tle propagate --tle-file F --minutes LIST [--frame teme|gcrf] [--gravity wgs72|wgs84]
//                         [--opsmode improved|afspc]
// SGP4 (astro/sgp4) states of every element set of the file at the listed minutes since each set's epoch, as JSON:
// per time tsince_min, epoch (ISO UTC), r_m, v_m_s (SI), frame, status (the SGP4 outcome; r_m and v_m_s are null
// unless it is "ok"). The file is TLE text (two- or three-line) or a CCSDS OMM in KVN, XML or JSON (recognised
// by its first character). TEME is SGP4's own frame; GCRF goes through astro/frames with the tool's standard
// Earth orientation (the bundled IERS EOP file or DRAGFLEET_EOP_FILE).
#include "services/cli/cmd_tle.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "astro/sgp4/sgp4_propagator.hpp"
#include "astro/sgp4/tle.hpp"
#include "services/cli/cli_common.hpp"
#include "services/ingest/omm_reader.hpp"

#include "astro/frames/frame.hpp"

namespace dragfleet::cli {

namespace {

namespace sgp4 = astro::sgp4;

struct TleArgs {
  std::string file;
  std::string minutes;
  std::string frame = "teme";
  std::string gravity = "wgs72";
  std::string opsmode = "improved";
};

/// "0,60,120" or "start:stop:step" (stop included when a step lands on it), in minutes.
std::vector<double> parse_minutes(const std::string& text) {
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    const auto a = text.find(':');
    const auto b = text.find(':', a + 1);
    if (b == std::string::npos) throw UsageError("--minutes: expected start:stop:step, got '" + text + "'");
    const double start = parse_finite("--minutes", text.substr(0, a));
    const double stop = parse_finite("--minutes", text.substr(a + 1, b - a - 1));
    const double step = parse_finite("--minutes", text.substr(b + 1));
    if (!(step > 0.0) || stop < start) throw UsageError("--minutes: need step > 0 and stop >= start in '" + text + "'");
    const double n = std::floor((stop - start) / step + 1e-9);
    if (n > 100000) throw UsageError("--minutes: more than 100000 times in '" + text + "'");
    for (int k = 0; k <= static_cast<int>(n); ++k) out.push_back(start + k * step);
    return out;
  }
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    out.push_back(parse_finite("--minutes", text.substr(pos, comma - pos)));
    pos = comma + 1;
  }
  return out;
}

std::vector<sgp4::GpElementSet> read_element_sets(const std::string& path) {
  const std::string text = read_file("--tle-file", path);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw UsageError("--tle-file " + path + ": empty file");
  std::vector<sgp4::GpElementSet> out;
  const auto messages = [&out](const std::vector<ingest::OmmMessage>& m) {
    for (const auto& message : m) out.push_back(message.elements);
  };
  if (text.compare(first, 14, "CCSDS_OMM_VERS") == 0) out.push_back(ingest::parse_omm_kvn(text).elements);
  else if (text[first] == '<') messages(ingest::parse_omm_xml(text));
  else if (text[first] == '[' || text[first] == '{') messages(ingest::parse_omm_json(text));
  else out = sgp4::parse_tle_text(text);
  if (out.empty()) throw UsageError("--tle-file " + path + ": no element set");
  return out;
}

sgp4::Sgp4Options options_of(const TleArgs& args) {
  sgp4::Sgp4Options o;
  if (args.gravity == "wgs72") o.gravity = sgp4::GravityModel::kWgs72;
  else if (args.gravity == "wgs84") o.gravity = sgp4::GravityModel::kWgs84;
  else if (args.gravity == "wgs72old") o.gravity = sgp4::GravityModel::kWgs72Old;
  else throw UsageError("--gravity: expected wgs72, wgs84 or wgs72old, got '" + args.gravity + "'");
  if (args.opsmode == "improved") o.opsmode = sgp4::OpsMode::kImproved;
  else if (args.opsmode == "afspc") o.opsmode = sgp4::OpsMode::kAfspc;
  else throw UsageError("--opsmode: expected improved or afspc, got '" + args.opsmode + "'");
  return o;
}

/// The state in the requested frame (TEME as SGP4 gives it, or GCRF).
nlohmann::json state_json(const sgp4::TemeState& s, bool gcrf) {
  nlohmann::json j;
  j["tsince_min"] = s.tsince_min;
  j["epoch"] = s.epoch.to_iso8601_utc(6);
  j["frame"] = gcrf ? "GCRF" : "TEME";
  j["status"] = std::string(sgp4::to_string(s.status));
  j["status_code"] = sgp4::code(s.status);
  if (!s.ok()) {
    j["r_m"] = nullptr;
    j["v_m_s"] = nullptr;
    return j;
  }
  astro::Vec3 r = s.r_teme_m, v = s.v_teme_m_s;
  if (gcrf) {
    const astro::StateTransform t = astro::frame_transform(astro::Frame::kTeme, astro::Frame::kGcrf, s.epoch,
                                                           *astro::EarthOrientation::standard());
    v = t.velocity(r, v);
    r = t.position(r);
  }
  j["r_m"] = to_json(r);
  j["v_m_s"] = to_json(v);
  return j;
}

void run_propagate(const TleArgs& args) {
  bool gcrf = false;
  if (args.frame == "gcrf") {
    gcrf = true;
  } else if (args.frame != "teme") {
    throw UsageError("--frame: expected teme or gcrf, got '" + args.frame + "'");
  }
  const std::vector<double> minutes = parse_minutes(args.minutes);
  const sgp4::Sgp4Options options = options_of(args);
  nlohmann::json out;
  out["theory"] = "SGP4/SDP4 (Vallado et al. 2006, AIAA 2006-6753), " + args.gravity + ", " + args.opsmode + " mode";
  out["units"] = "SI: metres, metres per second; tsince in minutes";
  out["element_sets"] = nlohmann::json::array();
  for (const sgp4::GpElementSet& set : read_element_sets(args.file)) {
    const sgp4::Sgp4Propagator prop(set, options);
    nlohmann::json e;
    e["object_name"] = set.object_name;
    e["object_id"] = set.object_id;
    e["catalog_number"] = set.catalog_number;
    e["element_set_epoch"] = set.epoch.to_iso8601_utc(6);
    e["states"] = nlohmann::json::array();
    for (const double t : minutes) e["states"].push_back(state_json(prop.propagate_minutes(t), gcrf));
    out["element_sets"].push_back(e);
  }
  print_json(out);
}

}  // namespace

void register_tle(CLI::App& app) {
  CLI::App* tle = app.add_subcommand("tle", "Element sets (TLE, CCSDS OMM): SGP4 states");
  tle->require_subcommand(1);
  auto args = std::make_shared<TleArgs>();
  CLI::App* sub = tle->add_subcommand("propagate", "SGP4 states of every element set of a file at listed minutes");
  sub->add_option("--tle-file", args->file, "TLE text (2 or 3 lines per set) or CCSDS OMM (KVN, XML, JSON)")
      ->required();
  sub->add_option("--minutes", args->minutes, "Minutes since each set's epoch: 0,60,120 or start:stop:step")
      ->required();
  sub->add_option("--frame", args->frame, "Output frame: teme (SGP4's) or gcrf");
  sub->add_option("--gravity", args->gravity, "SGP4 constants: wgs72 (operational standard), wgs84, wgs72old");
  sub->add_option("--opsmode", args->opsmode, "improved (default) or afspc");
  sub->callback([args] { run_propagate(*args); });
}

}  // namespace dragfleet::cli
