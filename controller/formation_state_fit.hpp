#pragma once
// The relative state a formation re-plan starts from, estimated from an arc of OD (pure). A single OD state of
// each satellite gives the mean semi-major axis difference only to ~2.4 m per 1 mm/s of velocity noise
// (delta a = 2 a^2 v dv / mu), i.e. ~23 m of along-track drift per orbit: more than the whole terminal budget. The
// arc since the last re-plan is therefore fitted against the plan in force: every OD pair is turned into the
// planner's state (Brouwer mean elements, angles unwrapped onto the plan's, yaw of the plan in force) and its
// residual from the plan's state at that epoch is fitted per satellite element by
//   a:      c0 + c1 tau                                       (tau = t - t_end <= 0)
//   lambda: e0 + k (c0 tau + c1 tau^2 / 2),  k = -3/2 n / a    (the along-track drift of an a residual)
//   i, q1, q2, Omega: a constant
// (least squares in metre-equivalents: angles times a) for delta E. For the chief, lambda is fitted apart (offset
// and a free rate): its residual also carries the planner's gravity-model error (J2 secular only against the
// truth's field), which cancels in delta E but would read as an a error of ~100 m. The estimate at the
// arc's end is the plan's state there plus the fitted residual (c0, e0, constants). An arc of one pair is the pair.
#include <vector>

#include <Eigen/Core>

#include "astro/elements/orbit_state.hpp"
#include "controller/formation_maneuver_state.hpp"
#include "planner3d/maneuver_request.hpp"

namespace dragfleet::controller {

/// OD of the pair at one epoch: osculating GCRF states (the estimator's or the OD provider's).
struct FormationOd {
  astro::Epoch epoch;
  astro::CartesianState chief, deputy;
};

/// Brouwer mean nonsingular elements (J2, first order) of a GCRF state, the zonal theory applied in CIRS (z = the
/// Earth's pole, astro::EarthOrientation::standard()): in GCRF the pole is ~0.2 deg off z in 2016, which leaves a
/// ~100 m once-per-orbit term in the chief's mean a (measured: -96 / +41 m in two consecutive arcs).
astro::MeanNonsingular mean_elements_in_cirs(const astro::CartesianState& gcrf);
/// The inverse: the GCRF osculating state of mean elements about the CIRS pole.
astro::CartesianState gcrf_state_of_cirs_mean(const astro::MeanNonsingular& mean);

/// The planner's 16-state of one OD pair against the plan in force: mean_elements_in_cirs of both, delta E = E_D - E_C, the mean longitude and node unwrapped onto the plan's (they grow past 2 pi along a
/// plan), and the yaw and yaw rate of the plan in force at the epoch (what the satellites fly), clamped to the
/// request's bounds.
Eigen::Matrix<double, 16, 1> measured_traub_state(const FormationOd& od, const FormationPlanInForce& plan,
                                                  const planner3d::ManeuverRequest& request);

struct FormationStateFit {
  Eigen::Matrix<double, 16, 1> state;  //!< at the last epoch of the arc
  int samples = 0;
  /// RMS of the fit residuals of delta a and of a delta lambda [m] (the OD noise as the fit saw it).
  double rms_delta_a_m = 0.0;
  double rms_delta_lambda_m = 0.0;
};

/// Throws InvalidArgument for an empty arc or epochs not ascending.
FormationStateFit fit_formation_state(const std::vector<FormationOd>& arc, const FormationPlanInForce& plan,
                                      const planner3d::ManeuverRequest& request);

}  // namespace dragfleet::controller
