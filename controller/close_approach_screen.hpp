#pragma once
// Close-approach screening between members of one fleet (issue 24): from each satellite's trajectory - states
// sampled at common epochs (the controller's prediction of the plan, or the simulator's truth) - every pair's
// minimum distance over the span and every approach closer than a threshold, with its epoch and its radial,
// along-track and cross-track components.
//
// Method: for each pair the separation is evaluated at the samples; each local minimum of |r_j - r_i| among the
// samples, and each change of sign of the along-track separation, brackets a candidate, refined by Brent's
// minimisation of |r_j(t) - r_i(t)| (Boost.Math) with each satellite's state between two samples by cubic Hermite
// interpolation on position and velocity. The Hermite error of the relative position is about
// (n h)^4 / 384 of the separation (n: mean motion, h: sample step): 3e-5 at h = 300 s, 2.5e-3 at 900 s at LEO.
// A pair's approaches closer than merge_gap_s to each other (the orbit-by-orbit minima while two satellites pass
// each other slowly) are one encounter: the closest of them is reported, with how many there were.
//
// Pure: values in, values out.
#include <string>
#include <vector>

#include "astro/elements/orbit_state.hpp"

namespace dragfleet::controller {

struct CloseApproachOptions {
  double threshold_m = 1000.0;     //!< report approaches closer than this
  double merge_gap_s = 86400.0;    //!< a pair's approaches closer in time than this are one encounter
  void validate() const;           //!< throws InvalidArgument naming the option
};

/// One satellite's trajectory: states at ascending epochs (every trajectory of one screening on the same epochs).
struct SampledTrajectory {
  std::string id;
  std::vector<astro::CartesianState> states;
};

struct CloseApproach {
  std::string first_id, second_id;  //!< in the order of the input trajectories
  astro::Epoch epoch;               //!< time of closest approach
  double distance_m = 0.0;
  /// r_second - r_first in the first satellite's RSW frame: radial along r, cross-track along r x v, along-track
  /// completing the triad.
  double radial_m = 0.0, along_track_m = 0.0, cross_track_m = 0.0;
  double relative_speed_m_s = 0.0;  //!< |v_second - v_first| at the epoch
  int passes = 1;                   //!< how many approaches below the threshold this encounter merges
};

struct PairMinimum {
  std::string first_id, second_id;
  astro::Epoch epoch;
  double distance_m = 0.0;
  /// The pair was not propagated (plan_screening.hpp's pruning, controller/close_approach_bound.hpp):
  /// distance_m is a lower bound of its closest approach over the span, epoch the span's start.
  bool lower_bound = false;
};

struct CloseApproachScreen {
  double threshold_m = 0.0;
  astro::Epoch from, to;                    //!< the span screened
  std::vector<CloseApproach> approaches;    //!< encounters below the threshold, by epoch
  std::vector<PairMinimum> pair_minima;     //!< every pair's closest approach over the span (or a lower bound)
};

/// Throws InvalidArgument when the trajectories do not share their epochs or have fewer than two samples.
/// `skip_pairs` (row-major n x n, pair i < j at i * n + j): pairs not screened - neither approaches nor a pair
/// minimum (the caller has shown them far apart, plan_screening.hpp).
CloseApproachScreen screen_close_approaches(const std::vector<SampledTrajectory>& trajectories,
                                            const CloseApproachOptions& options = {},
                                            const std::vector<bool>* skip_pairs = nullptr);

/// The state at `t` (inside the trajectory's span) by cubic Hermite interpolation of the bracketing samples.
astro::CartesianState interpolate_state(const SampledTrajectory& trajectory, const astro::Epoch& t);

}  // namespace dragfleet::controller
