#pragma once
// The seam between the service and the controllers: a fleet's daily cycle as a function from the inputs the
// service gathered (configuration, latest accepted OD per satellite, slot plan, the plan in force) to the outcome
// it stores and serves (command windows per satellite, predictions, phasing time, decay cost, status + message).
//
// The service adds no physics: it only gathers inputs, enforces the safety rules (stale OD refuses the cycle;
// a satellite without OD is left out, stays in its safe low-drag mode and is flagged), calls the runner on a
// worker thread, and stores the outcome (and the controller's state) as a new plan version. The phasing campaign
// (controller/phasing_campaign.hpp,
// Planet), the LQR pitch controller (Mazal) and others plug in as CycleRunner implementations registered per
// fleet method in services/daemon/runner_wiring.cpp. A method with no runner wired is refused with 501.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "astro/time/epoch.hpp"
#include "estimator/relative_state_estimator.hpp"
#include "services/daemon/job_control.hpp"

namespace dragfleet::service {

struct SatelliteConfig {
  std::string id;  //!< satellite name within the fleet
  double mass_kg = 0.0;
  double bc_low_kg_m2 = 0.0;   //!< ballistic coefficient m / (C_D A) in low drag (0 if not configured)
  double bc_high_kg_m2 = 0.0;  //!< ... in high drag
  nlohmann::json shape;        //!< panels / named shape, as configured (null if none)
  std::vector<std::string> attitude_modes;
};

enum class SlotPlanKind { kEqual, kFixed, kCustom };

struct SlotPlanConfig {
  SlotPlanKind kind = SlotPlanKind::kEqual;
  double spacing_deg = 0.0;         //!< kFixed
  std::vector<double> angles_deg;   //!< kCustom
};

struct FleetCycleRequest {
  std::string fleet;
  std::string method;  //!< phasing | lqr | formation3d
  std::optional<std::string> reference_satellite;
  astro::Epoch cycle_epoch;
  std::vector<SatelliteConfig> satellites;  //!< the satellites to command (each has OD in `od`)
  /// Every enabled satellite of the fleet, with or without OD (a campaign is told its whole fleet; satellites
  /// without OD yet are not under control).
  std::vector<SatelliteConfig> fleet_satellites;
  std::vector<estimator::SatelliteOd> od;   //!< latest accepted OD (epoch <= cycle_epoch) per satellite, same order
  SlotPlanConfig slots;
  std::optional<nlohmann::json> previous_plan;  //!< outputs of the plan in force, if any
  /// The controller state stored with the plan in force (CycleOutcome::campaign_state of its cycle), if any.
  std::optional<nlohmann::json> campaign_state;
  nlohmann::json settings = nlohmann::json::object();  //!< fleet settings (horizon, tolerances, model names)
  bool dry_run = false;  //!< a what-if (proposed slot plan): nothing will be committed
};

enum class CommandKind { kHighDrag, kPitch, kYaw };

/// One command window. High-drag windows carry no profile; pitch/yaw windows carry the angle samples
/// ({"t": ISO-8601 UTC, "angle_deg": ...} or whatever the method defines) that the upload tool sends.
struct CommandWindow {
  astro::Epoch start;
  astro::Epoch end;
  CommandKind kind = CommandKind::kHighDrag;
  nlohmann::json profile;  //!< null for high drag
};

struct SatelliteCommands {
  std::string satellite;
  std::vector<CommandWindow> windows;
};

struct ThetaSample {
  astro::Epoch t;
  double theta_rad = 0.0;  //!< relative along-track angle (Planet Eq. 1)
};

struct SatellitePrediction {
  std::string satellite;
  std::vector<ThetaSample> theta;
  std::optional<double> slot_deg;        //!< assigned slot
  std::optional<double> phasing_time_s;  //!< time to reach it
};

enum class CycleStatus { kSucceeded, kFailed, kCancelled };

struct CycleOutcome {
  CycleStatus status = CycleStatus::kFailed;
  std::string message;
  std::vector<SatelliteCommands> commands;
  std::vector<SatellitePrediction> predictions;
  std::optional<double> phasing_time_s;  //!< the fleet's (largest) phasing time
  std::optional<double> decay_cost_m;    //!< semi-major-axis loss the plan costs
  /// Anything else the runner wants served: "relative_state", "control_authority", "bc_estimates",
  /// "slot_assignment" are served by the endpoints of the same names.
  nlohmann::json details = nlohmann::json::object();
  /// The controller's state after this cycle, stored with the plan in the same transaction and handed back as
  /// FleetCycleRequest::campaign_state to the next cycle of the fleet.
  std::optional<nlohmann::json> campaign_state;
};

class CycleRunner {
 public:
  virtual ~CycleRunner() = default;
  /// Recorded with every plan ("phasing-controller", "test-double", ...).
  virtual std::string name() const = 0;
  /// Runs on a worker thread. Returns an outcome; an exception counts as a failed cycle with its message.
  virtual CycleOutcome run(const FleetCycleRequest& request, JobControl& control) = 0;
};

std::string to_string(CommandKind kind);
std::string to_string(CycleStatus status);
std::string to_string(SlotPlanKind kind);

}  // namespace dragfleet::service
