// dragfleet frames: one state vector from one reference frame to another at an epoch (astro/frames/frame.hpp),
// with the Earth orientation parameters used.
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/frames/frame.hpp"
#include "services/cli/cli_common.hpp"
#include "services/cli/earth_orientation_option.hpp"

namespace dragfleet::cli {

namespace {

struct FramesArgs {
  std::string from, to, epoch, r, v, eop, theory = "iers2010";
  bool no_eop = false;
};

astro::Frame frame_option(const std::string& option, const std::string& name) {
  const auto f = astro::parse_frame_name(name);
  if (!f) {
    throw UsageError("option " + option + ": unknown frame '" + name +
                     "' (GCRF, ICRF, EME2000, J2000, MOD, TOD, TEME, TIRS, PEF, ITRF, ITRFyyyy)");
  }
  return *f;
}

void run(const FramesArgs& a) {
  const astro::Frame from = frame_option("--from", a.from);
  const astro::Frame to = frame_option("--to", a.to);
  const astro::Epoch epoch = parse_epoch("--epoch", a.epoch);
  const astro::Vec3 r = parse_vec3("--r-m", a.r);
  const astro::Vec3 v = a.v.empty() ? astro::Vec3::Zero() : parse_vec3("--v-m-s", a.v);
  astro::EarthOrientationTheory theory = astro::EarthOrientationTheory::kIers2010Cio;
  if (a.theory == "fk5") {
    theory = astro::EarthOrientationTheory::kIau76Fk5;
  } else if (a.theory != "iers2010") {
    throw UsageError("option --theory: '" + a.theory + "' is not iers2010 or fk5");
  }
  std::shared_ptr<const astro::EopTable> table;
  if (!a.no_eop) {
    const auto loaded = load_earth_orientation("--eop", a.eop.empty() ? eop_file_path() : a.eop);
    table = std::shared_ptr<const astro::EopTable>(loaded, loaded->table());
  }
  // Outside the file's span the answer would silently lose polar motion and UT1: refuse instead (--no-eop says it).
  const astro::EarthOrientation earth(table, a.no_eop ? astro::EopFallback::kZero : astro::EopFallback::kThrow, theory);
  astro::EarthOrientationValues eop;
  try {
    eop = earth.values_at(epoch);
  } catch (const DataUnavailable& e) {
    throw UsageError(std::string("option --epoch: ") + e.what() + " (use --no-eop to neglect the EOP)");
  }
  const astro::StateTransform t = astro::frame_transform(from, to, epoch, earth);
  constexpr double kArcsec = 180.0 * 3600.0 / astro::constants::kPi;
  nlohmann::json out;
  out["epoch"] = epoch.to_iso8601_utc(6);
  out["from"] = std::string(astro::frame_name(from));
  out["frame"] = std::string(astro::frame_name(to));
  out["r_m"] = to_json(t.position(r));
  out["v_m_s"] = to_json(t.velocity(r, v));
  out["earth_orientation"] = earth.description();
  out["eop"] = {{"x_pole_arcsec", eop.x_pole_rad * kArcsec},
                {"y_pole_arcsec", eop.y_pole_rad * kArcsec},
                {"ut1_minus_utc_s", eop.ut1_minus_utc_s},
                {"lod_s", eop.lod_s},
                {"dx_arcsec", eop.dx_rad * kArcsec},
                {"dy_arcsec", eop.dy_rad * kArcsec},
                {"predicted", eop.predicted},
                {"from_data", eop.from_data}};
  print_json(out);
}

}  // namespace

void register_frames(CLI::App& app) {
  auto args = std::make_shared<FramesArgs>();
  CLI::App* sub = app.add_subcommand("frames", "Convert a state vector between reference frames (IERS 2010)");
  sub->add_option("--from", args->from, "Frame of the input: GCRF, EME2000, MOD, TOD, TEME, TIRS, ITRF, ...")->required();
  sub->add_option("--to", args->to, "Frame of the output")->required();
  sub->add_option("--epoch", args->epoch, "Epoch, ISO-8601 UTC")->required();
  sub->add_option("--r-m", args->r, "Position [m]: x,y,z")->required();
  sub->add_option("--v-m-s", args->v, "Velocity [m/s]: vx,vy,vz (default 0,0,0)");
  auto* eop = sub->add_option("--eop", args->eop, "IERS finals2000A file (default: the bundled one or $DRAGFLEET_EOP_FILE)");
  sub->add_flag("--no-eop", args->no_eop, "Neglect polar motion, UT1-UTC, LOD and the pole offsets")->excludes(eop);
  sub->add_option("--theory", args->theory, "iers2010 (IAU 2006/2000A, CIO based; default) or fk5 (IAU-76/FK5)");
  sub->callback([args] { run(*args); });
}

}  // namespace dragfleet::cli
