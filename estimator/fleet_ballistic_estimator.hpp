#pragma once
// Planet's mitigation of the authority shortfall (Foster et al. 2017, "Lessons learned", Fig. 12): the ballistic
// coefficients of every satellite re-estimated each cycle from its own decay - the OD-derived mean a at each cycle
// against the modelled drag integrals of the commands it flew in between - with a prior pooled over the fleet,
// whose Doves are of one design.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "astro/time/epoch.hpp"

namespace dragfleet::estimator {

struct FleetBallisticOptions {
  double nominal_bc_low_kg_m2 = 0.0;   //!< the controller's prior before anything is learnt
  double nominal_bc_high_kg_m2 = 0.0;
  std::size_t window_arcs = 30;        //!< the batch window: the last N arcs (cycles) of each satellite
  double arc_sigma_m = 10.0;           //!< [m] 1-sigma of one cycle's mean a
  /// ... of the satellites whose OD is noisier or better than the fleet's default (a TLE-only satellite in a GPS
  /// fleet: estimator/od_noise_model.hpp); their fits weigh their own records accordingly against the prior.
  std::map<std::string, double> arc_sigma_by_satellite_m;
  double pooled_relative_sigma = 0.1;  //!< 1-sigma (relative, on 1/BC) of the fleet-pooled prior
  /// false: plain mean of 1/BC over the satellites that flew the mode for two days' worth of drag; true: mean
  /// weighted by each fit's inverse variance in 1/BC.
  bool weighted_pooling = false;
};

struct BallisticUpdate {
  std::string id;
  double bc_low_kg_m2 = 0.0;
  double bc_high_kg_m2 = 0.0;
};

/// One satellite's records: the mean a at each record epoch and, for each arc between two records, the modelled
/// drag integral and the commanded high-drag share (g_total_kg_m[j] and high_fraction[j] belong to the arc that
/// ends at record j + 1).
struct BallisticArcHistory {
  std::vector<astro::Epoch> epochs;
  std::vector<double> mean_a_m;
  std::vector<double> g_total_kg_m;
  std::vector<double> high_fraction;
};

class FleetBallisticEstimator {
 public:
  explicit FleetBallisticEstimator(FleetBallisticOptions options);
  /// ... continuing from records kept earlier (histories()); throws InvalidArgument for an inconsistent history.
  FleetBallisticEstimator(FleetBallisticOptions options, std::map<std::string, BallisticArcHistory> histories);
  /// The records in force: only the last max(window_arcs + 1, 6) records of each satellite are kept, since
  /// estimate() reads no further back.
  const std::map<std::string, BallisticArcHistory>& histories() const { return histories_; }

  /// The epoch of satellite `id`'s last record, if any.
  std::optional<astro::Epoch> last_record(const std::string& id) const;
  /// Satellite `id`'s mean a [m] at `epoch`, with the arc since its previous record (ignored for its first):
  /// the modelled total drag integral G = integral (a^2 / mu) rho |v_rel| (v . v_rel) dt over it [kg/m] (<= 0: no
  /// model, which ends the usable window) and the commanded high-drag share of the arc.
  void record(const std::string& id, const astro::Epoch& epoch, double mean_a_m, double arc_g_total_kg_m,
              double arc_high_fraction);
  /// The estimates of every satellite with at least six usable records (in id order), each satisfying
  /// BC_L > BC_H: pass 1 fits each against the nominal prior; the mean of the satellites that have flown a mode
  /// for more than two days' worth of drag integral (`day_g_kg_m`) becomes that mode's prior (pass 2), so that a
  /// satellite learns its high-drag BC before it first brakes with it, which its own history alone cannot give
  /// (the reference typically flies high drag only to brake the others). A mode a satellite has not flown in the
  /// window therefore takes the fleet's value. A fit the data make non-physical is left out (the controller keeps
  /// its previous estimate).
  std::vector<BallisticUpdate> estimate(double day_g_kg_m) const;

 private:
  FleetBallisticOptions options_;
  std::map<std::string, BallisticArcHistory> histories_;
};

}  // namespace dragfleet::estimator
