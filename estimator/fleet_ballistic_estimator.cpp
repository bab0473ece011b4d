#include "estimator/fleet_ballistic_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "astro/core/errors.hpp"
#include "estimator/ballistic_coefficient_estimator.hpp"

namespace dragfleet::estimator {

FleetBallisticEstimator::FleetBallisticEstimator(FleetBallisticOptions options) : options_(options) {
  if (!(options_.nominal_bc_low_kg_m2 > options_.nominal_bc_high_kg_m2 && options_.nominal_bc_high_kg_m2 > 0.0)) {
    throw InvalidArgument("FleetBallisticEstimator: nominal BCs must satisfy BC_L > BC_H > 0");
  }
  if (options_.window_arcs < 1) throw InvalidArgument("FleetBallisticEstimator: window_arcs must be >= 1");
}

FleetBallisticEstimator::FleetBallisticEstimator(FleetBallisticOptions options,
                                                 std::map<std::string, BallisticArcHistory> histories)
    : FleetBallisticEstimator(options) {
  for (const auto& [id, h] : histories) {
    if (h.mean_a_m.size() != h.epochs.size() || h.g_total_kg_m.size() != h.high_fraction.size() ||
        (!h.epochs.empty() && h.g_total_kg_m.size() + 1 != h.epochs.size())) {
      throw InvalidArgument("FleetBallisticEstimator: inconsistent history of '" + id + "'");
    }
  }
  histories_ = std::move(histories);
}

std::optional<astro::Epoch> FleetBallisticEstimator::last_record(const std::string& id) const {
  const auto it = histories_.find(id);
  if (it == histories_.end() || it->second.epochs.empty()) return std::nullopt;
  return it->second.epochs.back();
}

void FleetBallisticEstimator::record(const std::string& id, const astro::Epoch& epoch, double mean_a_m,
                                     double arc_g_total_kg_m, double arc_high_fraction) {
  BallisticArcHistory& h = histories_[id];
  if (!h.epochs.empty()) {
    h.g_total_kg_m.push_back(arc_g_total_kg_m);
    h.high_fraction.push_back(arc_high_fraction);
  }
  h.epochs.push_back(epoch);
  h.mean_a_m.push_back(mean_a_m);
  // estimate() reads the last window_arcs + 1 records (and needs six): older ones change nothing.
  const std::size_t keep = std::max<std::size_t>(options_.window_arcs + 1, 6);
  if (h.epochs.size() > keep) {
    const auto drop = static_cast<std::ptrdiff_t>(h.epochs.size() - keep);
    h.epochs.erase(h.epochs.begin(), h.epochs.begin() + drop);
    h.mean_a_m.erase(h.mean_a_m.begin(), h.mean_a_m.begin() + drop);
    h.g_total_kg_m.erase(h.g_total_kg_m.begin(), h.g_total_kg_m.begin() + drop);
    h.high_fraction.erase(h.high_fraction.begin(), h.high_fraction.begin() + drop);
  }
}

std::vector<BallisticUpdate> FleetBallisticEstimator::estimate(double day_g_kg_m) const {
  // The usable window of each satellite: its last window_arcs arcs, cut after the last arc without a model.
  std::map<std::string, std::vector<estimator::DecayObservation>> windows;
  for (const auto& [id, h] : histories_) {
    if (h.mean_a_m.size() < 6) continue;
    const std::size_t n = h.mean_a_m.size();
    std::size_t first = n > options_.window_arcs + 1 ? n - options_.window_arcs - 1 : 0;
    for (std::size_t j = first + 1; j < n; ++j) {
      if (h.g_total_kg_m[j - 1] <= 0.0) first = j;
    }
    std::vector<estimator::DecayObservation> history;
    estimator::DecayIntegrals cumulative;
    for (std::size_t j = first; j < n; ++j) {
      if (j > first) {
        const double g = h.g_total_kg_m[j - 1];
        cumulative.low_kg_m += g * (1.0 - h.high_fraction[j - 1]);
        cumulative.high_kg_m += g * h.high_fraction[j - 1];
      }
      history.push_back({h.mean_a_m[j], cumulative});
    }
    if (history.size() < 6) continue;
    windows[id] = std::move(history);
  }

  // Pass 1: each satellite against the nominal prior; the fleet mean of x = 1/BC over those that flew the mode
  // long enough, plain or weighted by each fit's inverse variance (sigma_x = sigma_BC / BC^2): a satellite that
  // flew two days of high drag in the window knows x_H several times worse than one that flew twenty (flock3p,
  // plain mean: the fleet's BC_H estimate swung 19-32 kg/m^2 within weeks against a true ~23). Weighted pooling
  // is off by default: on flock2p it phased later (day 539 against 490).
  const estimator::BallisticCoefficientPrior nominal{options_.nominal_bc_low_kg_m2, options_.nominal_bc_high_kg_m2,
                                                     0.5, options_.arc_sigma_m};
  auto own_sigma = [&](estimator::BallisticCoefficientPrior p, const std::string& id) {
    if (const auto it = options_.arc_sigma_by_satellite_m.find(id); it != options_.arc_sigma_by_satellite_m.end()) {
      p.arc_sigma_m = it->second;
    }
    return p;
  };
  double sum_xl = 0.0, sum_xh = 0.0, w_l = 0.0, w_h = 0.0;
  int n_l = 0, n_h = 0;
  auto weight = [&](double bc, double sigma_bc) {
    if (!options_.weighted_pooling) return 1.0;
    const double sigma_x = sigma_bc / (bc * bc);
    return sigma_x > 0.0 && std::isfinite(sigma_x) ? 1.0 / (sigma_x * sigma_x) : 0.0;
  };
  for (const auto& [id, history] : windows) {
    try {
      const auto bc = estimator::estimate_ballistic_coefficients(history, own_sigma(nominal, id));
      if (history.back().cumulative.low_kg_m > 2.0 * day_g_kg_m) {
        const double w = weight(bc.bc_low_kg_m2, bc.bc_low_sigma_kg_m2);
        sum_xl += w / bc.bc_low_kg_m2, w_l += w, ++n_l;
      }
      if (history.back().cumulative.high_kg_m > 2.0 * day_g_kg_m) {
        const double w = weight(bc.bc_high_kg_m2, bc.bc_high_sigma_kg_m2);
        sum_xh += w / bc.bc_high_kg_m2, w_h += w, ++n_h;
      }
    } catch (const dragfleet::Error&) {
    }
  }
  estimator::BallisticCoefficientPrior fleet_prior = nominal;
  if (n_l > 0 && n_h > 0 && w_l > 0.0 && w_h > 0.0) {
    fleet_prior.bc_low_kg_m2 = w_l / sum_xl;
    fleet_prior.bc_high_kg_m2 = w_h / sum_xh;
    fleet_prior.relative_sigma = options_.pooled_relative_sigma;
  }

  // Pass 2: each satellite against the fleet prior.
  std::vector<BallisticUpdate> out;
  for (const auto& [id, history] : windows) {
    try {
      const auto bc = estimator::estimate_ballistic_coefficients(history, own_sigma(fleet_prior, id));
      if (bc.bc_low_kg_m2 > bc.bc_high_kg_m2) out.push_back({id, bc.bc_low_kg_m2, bc.bc_high_kg_m2});
    } catch (const dragfleet::Error&) {
      // Data that imply a non-physical BC: no update.
    }
  }
  return out;
}

}  // namespace dragfleet::estimator
