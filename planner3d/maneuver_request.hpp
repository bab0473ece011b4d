#pragma once
// A 3D formation maneuver request (Traub Sec. 4.1, Tables 1, 3, 5, 7) and its JSON form. The JSON is parsed from
// a string handed in by the caller (the planner reads no files); units at this edge are degrees, km, hours or
// orbits as the key names say, SI inside.
//
// {
//   "name": "traub-1",                                   (optional)
//   "epoch_utc": "2016-10-22T00:00:00Z",
//   "chief_mean_elements": {"a_km": 6678.137, "e": 0.001, "i_deg": 98, "raan_deg": 10, "argp_deg": 30,
//                           "true_anomaly_deg": 60},     (Brouwer mean elements at the epoch)
//   "initial_formation": {"rho_m": 0, "alpha0_deg": 0, "rho_z_m": 80, "beta0_deg": 90, "d_m": 30000, "v_d_m_s": 0},
//   "final_formation":   {...same keys...},               (missing keys are 0)
//   "chief":  {"shape": "traub-3u", "mass_kg": 5, "inertia_z_kg_m2": 0.0412, "max_wheel_torque_n_m": 2.3e-5},
//   "deputy": {...},                                      (mass and inertia default to the shape's)
//   "bounds": {"psi_max_deg": 90, "psi_dot_max_deg_s": 0.1,
//              "t_f_min_orbits": 15.5, "t_f_max_orbits": 16.5, "t_f_guess_orbits": 16},
//              (or t_f_min_h / t_f_max_h / t_f_guess_h; one orbit = 2 pi sqrt(a^3/mu) of the initial chief)
//   "space_weather": {"model": "constant", "f107_sfu": 140, "f107a_sfu": 140, "ap": 15},   (ISO 14222 default)
//   "solver": {"hessian": "exact" | "limited-memory", "intervals_per_orbit": 8, "points_per_interval": 4,
//              "min_points": 4, "max_points": 8, "mesh_tolerance": 1.0, "max_mesh_iterations": 4,
//              "warmup_iterations": 15,
//              "ipopt_tolerance": 1e-5, "constraint_tolerance": 1e-8, "max_iterations": 1000,
//              "max_cpu_time_s": 600,
//              "verify_truth_model": true}
// }
// Unknown keys are refused (a misspelt key would otherwise silently fall back to a default).
#include <string>
#include <string_view>
#include <vector>

#include "astro/relative/formation_parameters.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::planner3d {

struct SatelliteRequest {
  std::string shape = "traub-3u";       //!< astro::spacecraft_shape_by_name
  double mass_kg = 0.0;                 //!< 0: the shape's
  double inertia_z_kg_m2 = 0.0;         //!< 0: the shape's I_zz
  double max_wheel_torque_n_m = 23e-6;  //!< Traub Sec. 4.1, Astrofein RW1
};

struct SolverRequest {
  bool exact_hessian = true;
  // Many short low-order intervals: the KKT fronts of an LGR interval are dense, so the factorisation costs grow
  // like N^2 per collocation point (docs/performance/planner3d.md).
  int intervals_per_orbit = 8;
  int points_per_interval = 4;
  int min_points = 4;
  int max_points = 8;
  double mesh_tolerance = 1.0;  //!< on the error estimate in units of the problem's error scale
  int warmup_iterations = 15;   //!< L-BFGS globalisation iterations before the exact-Hessian solve (0: none)
  int max_mesh_iterations = 4;
  double ipopt_tolerance = 1e-5;       //!< Ipopt "tol" (scaled optimality error; the objective is in km)
  double constraint_tolerance = 1e-8;  //!< Ipopt "constr_viol_tol" on the scaled defects and events
  int max_iterations = 1000;           //!< per Ipopt solve
  double max_cpu_time_s = 600.0;       //!< per Ipopt solve
  bool verify_truth_model = true;
};

struct ManeuverRequest {
  std::string name;
  astro::Epoch epoch;
  // Chief mean Keplerian elements (SI).
  double a_m = 0.0, e = 0.0, i_rad = 0.0, raan_rad = 0.0, argp_rad = 0.0, true_anomaly_rad = 0.0;
  astro::FormationParameters initial_formation, final_formation;
  SatelliteRequest chief, deputy;
  double psi_max_rad = 0.5 * 3.14159265358979323846;
  double psi_dot_max_rad_s = 0.1 * 3.14159265358979323846 / 180.0;
  double tf_min_s = 0.0, tf_max_s = 0.0, tf_guess_s = 0.0;
  double f107_sfu = 140.0, f107a_sfu = 140.0, ap = 15.0;
  SolverRequest solver;

  /// Throws InvalidArgument naming the first invalid value (inverted bounds, unknown shape, non-finite number,
  /// orbit below 100 km, ...).
  void validate() const;
};

/// Parses and validates. Throws ParseError (malformed JSON, wrong type, unknown or missing key; the message names
/// the key path) or InvalidArgument (a value out of its domain).
ManeuverRequest parse_maneuver_request(std::string_view json);

/// The JSON text of a built-in case ("traub-1", "traub-2", "traub-3": planner3d/cases/*.json, embedded at build
/// time); empty if the name is unknown.
std::string_view builtin_case_json(std::string_view name);
std::vector<std::string> builtin_case_names();

}  // namespace dragfleet::planner3d
