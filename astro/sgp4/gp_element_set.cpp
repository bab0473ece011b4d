#include "astro/sgp4/gp_element_set.hpp"

#include <cctype>
#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::astro::sgp4 {

namespace {
constexpr double kRevPerDayToRadPerSecond = constants::kTwoPi / constants::kSecondsPerDay;
constexpr double kRevPerDay2ToRadPerSecond2 = kRevPerDayToRadPerSecond / constants::kSecondsPerDay;
constexpr double kRevPerDay3ToRadPerSecond3 = kRevPerDay2ToRadPerSecond2 / constants::kSecondsPerDay;
}  // namespace

void set_elements_from_tle_units(GpElementSet& set, const GpElementsInTleUnits& p) {
  set.mean_motion_rad_s = p.mean_motion_rev_day * kRevPerDayToRadPerSecond;
  set.eccentricity = p.eccentricity;
  set.inclination_rad = p.inclination_deg * constants::kDegToRad;
  set.raan_rad = p.raan_deg * constants::kDegToRad;
  set.arg_perigee_rad = p.arg_perigee_deg * constants::kDegToRad;
  set.mean_anomaly_rad = p.mean_anomaly_deg * constants::kDegToRad;
  set.mean_motion_dot_rad_s2 = 2.0 * p.mean_motion_dot_over_2_rev_day2 * kRevPerDay2ToRadPerSecond2;
  set.mean_motion_ddot_rad_s3 = 6.0 * p.mean_motion_ddot_over_6_rev_day3 * kRevPerDay3ToRadPerSecond3;
  set.bstar_per_earth_radius = p.bstar_per_earth_radius;
}

GpElementsInTleUnits tle_units_of(const GpElementSet& s) {
  GpElementsInTleUnits p;
  p.mean_motion_rev_day = s.mean_motion_rad_s / kRevPerDayToRadPerSecond;
  p.eccentricity = s.eccentricity;
  p.inclination_deg = s.inclination_rad * constants::kRadToDeg;
  p.raan_deg = s.raan_rad * constants::kRadToDeg;
  p.arg_perigee_deg = s.arg_perigee_rad * constants::kRadToDeg;
  p.mean_anomaly_deg = s.mean_anomaly_rad * constants::kRadToDeg;
  p.mean_motion_dot_over_2_rev_day2 = s.mean_motion_dot_rad_s2 / (2.0 * kRevPerDay2ToRadPerSecond2);
  p.mean_motion_ddot_over_6_rev_day3 = s.mean_motion_ddot_rad_s3 / (6.0 * kRevPerDay3ToRadPerSecond3);
  p.bstar_per_earth_radius = s.bstar_per_earth_radius;
  return p;
}

std::optional<ElementRangeViolation> element_range_violation(const GpElementsInTleUnits& p) {
  const std::pair<const char*, double> values[] = {
      {"mean_motion", p.mean_motion_rev_day},     {"eccentricity", p.eccentricity},
      {"inclination", p.inclination_deg},         {"ra_of_asc_node", p.raan_deg},
      {"arg_of_pericenter", p.arg_perigee_deg},   {"mean_anomaly", p.mean_anomaly_deg},
      {"mean_motion_dot", p.mean_motion_dot_over_2_rev_day2},
      {"mean_motion_ddot", p.mean_motion_ddot_over_6_rev_day3},
      {"bstar", p.bstar_per_earth_radius}};
  for (const auto& [field, value] : values) {
    if (!std::isfinite(value)) return ElementRangeViolation{field, "not a finite number"};
  }
  if (p.eccentricity < 0.0 || p.eccentricity >= 1.0) {
    return ElementRangeViolation{"eccentricity", "eccentricity " + std::to_string(p.eccentricity) +
                                                     " outside [0, 1): not an orbit SGP4 can propagate"};
  }
  if (p.mean_motion_rev_day <= 0.0) {
    return ElementRangeViolation{"mean_motion", "mean motion " + std::to_string(p.mean_motion_rev_day) +
                                                    " rev/day: must be > 0"};
  }
  if (p.inclination_deg < 0.0 || p.inclination_deg > 180.0) {
    return ElementRangeViolation{"inclination", "inclination " + std::to_string(p.inclination_deg) +
                                                    " deg outside [0, 180]"};
  }
  return std::nullopt;
}

Epoch round_to_microsecond(const Epoch& epoch) {
  std::int64_t whole = epoch.tai_whole_seconds();
  auto us = static_cast<std::int64_t>(std::llround(epoch.tai_fraction_seconds() * 1e6));
  if (us >= 1000000) {
    whole += 1;
    us -= 1000000;
  }
  return Epoch::from_tai_parts(whole, static_cast<double>(us) / 1e6);
}

std::string omm_object_id_from_tle_designator(std::string_view d) {
  while (!d.empty() && d.front() == ' ') d.remove_prefix(1);
  while (!d.empty() && d.back() == ' ') d.remove_suffix(1);
  if (d.empty()) return "";
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  const auto upper = [](char c) { return c >= 'A' && c <= 'Z'; };
  bool ok = d.size() >= 5 && d.size() <= 8;
  for (std::size_t k = 0; ok && k < 5; ++k) ok = digit(d[k]);
  for (std::size_t k = 5; ok && k < d.size(); ++k) ok = upper(d[k]);
  if (!ok) throw ParseError("international designator '" + std::string(d) + "': expected YYNNNP (e.g. 98067A)");
  const int yy = (d[0] - '0') * 10 + (d[1] - '0');
  const int year = yy >= 57 ? 1900 + yy : 2000 + yy;
  return std::to_string(year) + "-" + std::string(d.substr(2, 3)) + std::string(d.substr(5));
}

}  // namespace dragfleet::astro::sgp4
