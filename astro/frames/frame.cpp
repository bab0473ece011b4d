#include "astro/frames/frame.hpp"

#include <array>

namespace dragfleet::astro {

std::string_view frame_name(Frame frame) {
  switch (frame) {
    case Frame::kGcrf: return "GCRF";
    case Frame::kEme2000: return "EME2000";
    case Frame::kMod: return "MOD";
    case Frame::kTod: return "TOD";
    case Frame::kTeme: return "TEME";
    case Frame::kTirs: return "TIRS";
    case Frame::kItrf: return "ITRF";
  }
  return "?";
}

std::optional<Frame> parse_frame_name(std::string_view name) {
  struct Alias {
    std::string_view name;
    Frame frame;
  };
  static constexpr std::array<Alias, 15> kAliases = {{{"GCRF", Frame::kGcrf},
                                                      {"ICRF", Frame::kGcrf},
                                                      {"EME2000", Frame::kEme2000},
                                                      {"J2000", Frame::kEme2000},
                                                      {"MOD", Frame::kMod},
                                                      {"TOD", Frame::kTod},
                                                      {"TEME", Frame::kTeme},
                                                      {"TIRS", Frame::kTirs},
                                                      {"PEF", Frame::kTirs},
                                                      {"ITRF", Frame::kItrf},
                                                      {"ITRF-93", Frame::kItrf},
                                                      {"ITRF-97", Frame::kItrf},
                                                      {"ITRF93", Frame::kItrf},
                                                      {"ITRF97", Frame::kItrf},
                                                      {"WGS84", Frame::kItrf}}};
  for (const auto& a : kAliases) {
    if (name == a.name) return a.frame;
  }
  // ITRFyyyy / ITRF_yyyy: ITRF2000, ITRF2005, ITRF2008, ITRF2014, ITRF2020, ...
  std::string_view year = name;
  if (year.substr(0, 4) != "ITRF") return std::nullopt;
  year.remove_prefix(4);
  if (!year.empty() && year.front() == '_') year.remove_prefix(1);
  if (year.size() != 4) return std::nullopt;
  for (const char c : year) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  return Frame::kItrf;
}

bool is_earth_fixed(Frame frame) { return frame == Frame::kTirs || frame == Frame::kItrf; }

namespace {
/// The transform taking states in `frame` to GCRF.
StateTransform to_gcrf(Frame frame, const Epoch& epoch, const EarthOrientation& earth) {
  switch (frame) {
    case Frame::kGcrf: return StateTransform::identity();
    case Frame::kEme2000: return EarthOrientation::eme2000_to_gcrf();
    case Frame::kMod: return earth.mod_to_gcrf(epoch);
    case Frame::kTod: return earth.tod_to_gcrf(epoch);
    case Frame::kTeme: return earth.itrf_to_gcrf(epoch).after(earth.teme_to_itrf(epoch));
    case Frame::kTirs: return earth.tirs_to_gcrf(epoch);
    case Frame::kItrf: return earth.itrf_to_gcrf(epoch);
  }
  return StateTransform::identity();
}
}  // namespace

StateTransform frame_transform(Frame from, Frame to, const Epoch& epoch, const EarthOrientation& earth) {
  if (from == to) return StateTransform::identity();
  // TEME <-> ITRF directly (the SGP4 users' path), without the round trip through GCRF.
  if (from == Frame::kTeme && to == Frame::kItrf) return earth.teme_to_itrf(epoch);
  if (from == Frame::kItrf && to == Frame::kTeme) return earth.teme_to_itrf(epoch).inverse();
  const StateTransform in = to_gcrf(from, epoch, earth);
  if (to == Frame::kGcrf) return in;
  return to_gcrf(to, epoch, earth).inverse().after(in);
}

}  // namespace dragfleet::astro
