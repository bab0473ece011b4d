#pragma once
// A closed-loop phasing scenario (sim/scenarios/*.json): the fleet, its deployment, the sky (truth models and
// their mismatch with the controller's), OD products, and the controller's configuration. Parsed strictly: an
// unknown key, a value of the wrong type or outside its range is a ScenarioError naming the key.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "astro/core/errors.hpp"
#include "astro/time/epoch.hpp"
#include "controller/high_drag_schedule.hpp"
#include "controller/json_reader.hpp"
#include "controller/phasing_campaign.hpp"
#include "sim/truth_model.hpp"

namespace dragfleet::sim {

/// A refused scenario document: the message names the file and the key's path.
using ScenarioError = controller::OptionsError;

enum class DeploymentPattern {
  kUniform,    //!< along-track delta-v evenly spread over [-total/2, total/2]
  kRandom,     //!< seeded uniform draws over the same range (Planet's non-uniform spread)
  kTwoGroups,  //!< two equal groups at the ends of the range with a gap in the middle (Flock 3p)
  kNone,       //!< all at one point with no relative velocity (sin-105)
};

enum class SlotPlanKind { kEqual, kEqualWithPair, kFixedSpacing, kCustom };

struct ScenarioSlots {
  SlotPlanKind kind = SlotPlanKind::kEqual;
  double pair_spacing_deg = 3.6;      //!< kEqualWithPair: the held pair's spacing (Flock 2p)
  double spacing_deg = 0.0;           //!< kFixedSpacing
  std::vector<double> angles_deg;     //!< kCustom
};

struct Scenario {
  std::string name;
  std::string description;
  astro::Epoch epoch;
  int days = 30;
  /// When > 0, the run lasts max(days, this x the oracle bound) (at most 2000 days): a Monte Carlo that varies the
  /// altitude, the epoch or the fleet gives each run a span in proportion to what its truth allows.
  double span_over_oracle_bound = 0.0;
  unsigned long long seed = 1;

  // Orbit (all satellites start from one deployment point).
  double altitude_km = 510.0;
  double inclination_deg = 97.4;
  double raan_deg = 0.0;
  double arg_latitude_deg = 0.0;
  double eccentricity = 0.0;

  // Fleet.
  int satellites = 4;
  double mass_kg = 5.0;
  double bc_low_kg_m2 = 0.0;   //!< nominal (controller's prior) ballistic coefficients
  double bc_high_kg_m2 = 0.0;

  // Deployment.
  DeploymentPattern deployment = DeploymentPattern::kRandom;
  double deployment_spread_m_s = 0.5;  //!< total along-track delta-v spread
  double commissioning_stagger_days = 0.0;  //!< satellite k joins control at k * stagger / (n - 1) days

  // The sky.
  std::string truth_gravity = "egm96:10x10";
  std::string truth_atmosphere = "nrlmsise00";  //!< nrlmsise00 | exponential
  std::optional<double> exponential_match_density_kg_m3;  //!< scale the exponential model to this density ...
  std::optional<double> exponential_match_altitude_km;    //!< ... at this altitude
  /// ... or as the MEAN over the scenario's circular orbit (a = R_E + altitude_km): a circular orbit's geodetic
  /// altitude rises by up to 21 km towards the poles, so a point match at the equator leaves the orbit ~15 % thinner
  /// than a model with one density along the orbit (Sin et al.'s), i.e. the like-for-like match is this one.
  bool exponential_match_orbit_average = false;
  std::string space_weather = "cssi";  //!< cssi | constant
  TruthMismatch mismatch;
  controller::DutyCycle duty;

  // OD products.
  double od_position_sigma_m = 10.0;
  double od_velocity_sigma_m_s = 0.01;
  /// Satellites whose OD is a public element set's SGP4 state instead (TLE-like errors, sim/truth_model.hpp):
  /// "od.source": "tle" makes it every satellite, "od.tle_satellites" lists some; the controller is told the
  /// source and weighs it with its TLE noise model (estimator/od_noise_model.hpp).
  bool od_all_tle = false;
  std::vector<std::string> od_tle_satellites;
  TleLikeError od_tle_error;
  bool od_is_tle(const std::string& id) const;

  // The deployment's ground stations ("ground_stations": {"network", "stations", "min_elevation_deg"}), used when
  // the controller uplinks at contacts (controller.uplink_at_contacts): a bundled network of
  // data/groundstations/ by name, optionally only some of its stations (a sparse network).
  std::string ground_station_network = "ksat";
  std::vector<std::string> ground_station_names;  //!< empty: every station of the network
  double ground_station_min_elevation_deg = 5.0;

  // Controller: the cycle, the slot plan, and the campaign's options (controller/phasing_options_codec.hpp reads
  // the rest of the "controller" block; its OD sigmas default to the "od" block's, its atmosphere to the truth's
  // base model when that is the exponential one).
  double cycle_days = 1.0;
  ScenarioSlots slots;
  controller::PhasingCampaignOptions campaign;

  void validate() const;
};

/// The truth's base density model as a controller/model_factory.hpp spec ("nrlmsise00", "exponential:S").
std::string truth_atmosphere_spec(const Scenario& scenario);

/// The scenario's ground stations, read from `groundstations_dir`/<network>.json (data/groundstations/ by default);
/// ScenarioError for an unknown network or station.
std::vector<controller::GroundStation> scenario_ground_stations(const Scenario& scenario,
                                                                const std::string& groundstations_dir);

/// Parses a scenario document. `source` names it in error messages (file name or scenario name).
Scenario parse_scenario(std::string_view json_text, std::string_view source);

}  // namespace dragfleet::sim
