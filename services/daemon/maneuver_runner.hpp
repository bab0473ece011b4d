#pragma once
// The seam for 3D formation maneuvers (Traub: yaw-steered differential drag and lift, planned by direct
// collocation with Ipopt in planner3d/). A request names the chief and deputy, the epoch, and the initial and final
// relative-orbit (formation) parameters; the outcome is the yaw profile of both satellites over the maneuver
// window, which an operator may accept: it then becomes their yaw command schedule.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "astro/time/epoch.hpp"
#include "estimator/relative_state_estimator.hpp"
#include "services/daemon/cycle_runner.hpp"
#include "services/daemon/job_control.hpp"

namespace dragfleet::service {

/// Formation parameters of Traub Eq. 20-25 (units at the edge: m, deg; SI inside).
struct FormationParameters {
  double rho_m = 0.0;        //!< in-plane ellipse size
  double alpha0_rad = 0.0;   //!< in-plane phase
  double rho_z_m = 0.0;      //!< cross-track amplitude
  double beta0_rad = 0.0;    //!< cross-track phase
  double d_m = 0.0;          //!< along-track offset of the ellipse centre
  double v_d_m_s = 0.0;      //!< along-track drift rate
};

struct ManeuverRequest {
  std::string fleet;
  SatelliteConfig chief;
  SatelliteConfig deputy;
  estimator::SatelliteOd chief_od;
  estimator::SatelliteOd deputy_od;
  astro::Epoch start;  //!< maneuver start
  FormationParameters initial;
  FormationParameters final;
  std::optional<double> max_duration_s;
  nlohmann::json options = nlohmann::json::object();  //!< solver options (max_iterations, tolerances, bounds)
};

struct YawSample {
  astro::Epoch t;
  double yaw_rad = 0.0;
  std::optional<double> aoa_rad;
};

enum class ManeuverStatus { kPlanned, kFailed, kCancelled };

struct ManeuverOutcome {
  ManeuverStatus status = ManeuverStatus::kFailed;
  std::string message;
  astro::Epoch start;
  astro::Epoch end;  //!< start + t_f
  std::vector<YawSample> chief_yaw;
  std::vector<YawSample> deputy_yaw;
  std::optional<double> delta_a_chief_m;  //!< decay of the chief over the maneuver
  int iterations = 0;
  nlohmann::json details = nlohmann::json::object();
};

class ManeuverRunner {
 public:
  virtual ~ManeuverRunner() = default;
  virtual std::string name() const = 0;
  virtual ManeuverOutcome run(const ManeuverRequest& request, JobControl& control) = 0;
};

std::string to_string(ManeuverStatus status);
/// The JSON form of formation parameters at the API edge (m, deg, m/s), the keys of POST /api/v1/maneuvers and of
/// the planner's request file.
nlohmann::json formation_json(const FormationParameters& f);

}  // namespace dragfleet::service
