#pragma once
// Shared set-up of the formation re-planning tests: the 2-orbit maneuver of tests/planner3d/test_short_maneuver.cpp
// (Traub Table 1 chief, deputy 300 m ahead with 10 m cross-track -> the chief's position in 1.5-2.5 orbits), planned
// once per test binary with NRLMSISE-00 at ISO 14222 moderate activity, and OD made from a planned state.
#include <cmath>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "astro/atmosphere/nrlmsise00_atmosphere.hpp"
#include "astro/relative/nonsingular_vector.hpp"
#include "astro/spaceweather/constant_space_weather.hpp"
#include "controller/formation_replan.hpp"
#include "planner3d/maneuver_request.hpp"

namespace dragfleet::controller::test {

inline std::string short_request_json() {
  nlohmann::json r = nlohmann::json::parse(planner3d::builtin_case_json("traub-1"));
  r.erase("description");
  r["name"] = "two-orbit";
  r["initial_formation"] = {{"rho_m", 0}, {"alpha0_deg", 0}, {"rho_z_m", 10}, {"beta0_deg", 90}, {"d_m", 300}, {"v_d_m_s", 0}};
  r["final_formation"] = {{"rho_m", 0}, {"alpha0_deg", 0}, {"rho_z_m", 0}, {"beta0_deg", 0}, {"d_m", 0}, {"v_d_m_s", 0}};
  r["bounds"]["t_f_min_orbits"] = 1.5;
  r["bounds"]["t_f_max_orbits"] = 2.5;
  r["bounds"]["t_f_guess_orbits"] = 2.0;
  return r.dump();
}

inline FormationReplanEnvironment moderate_environment() {
  FormationReplanEnvironment env;
  env.atmosphere =
      std::make_shared<astro::Nrlmsise00Atmosphere>(std::make_shared<astro::ConstantSpaceWeather>(140.0, 140.0, 15.0));
  return env;
}

/// The initial plan of the short maneuver (planned once).
inline const FormationStart& short_start() {
  static const FormationStart start = start_formation_maneuver(short_request_json(), moderate_environment());
  return start;
}

/// OD of the pair exactly at the planned state of `plan` at `epoch` (the chief's and the deputy's mean elements
/// mapped to GCRF; no noise).
inline FormationOd od_on_plan(const FormationPlanInForce& plan, const astro::Epoch& epoch) {
  const Eigen::VectorXd x = plan.trajectory.state(epoch - plan.start);
  auto mean = [&](const astro::NsVector<double>& v) { return astro::mean_nonsingular_of(v, epoch); };
  const astro::NsVector<double> c = x.segment<6>(planner3d::traub_index::kChief);
  const astro::NsVector<double> d = c + astro::NsVector<double>(x.segment<6>(planner3d::traub_index::kDeltaE));
  return {epoch, gcrf_state_of_cirs_mean(mean(c)), gcrf_state_of_cirs_mean(mean(d))};
}

}  // namespace dragfleet::controller::test
