#include "command_gen/command_annealer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "astro/core/errors.hpp"

namespace dragfleet::command_gen {

void validate(const AnnealingSettings& a, const char* prefix) {
  const std::string p(prefix);
  if (!(a.t0 > 0.0) || !std::isfinite(a.t0)) {
    throw InvalidArgument(p + ".t0 = " + std::to_string(a.t0) + " must be finite and > 0");
  }
  if (!(a.shift_probability >= 0.0 && a.shift_probability <= 1.0)) {
    throw InvalidArgument(p + ".shift_probability = " + std::to_string(a.shift_probability) + " must be in [0, 1]");
  }
  if (!(a.reference_move_probability >= 0.0 && a.reference_move_probability <= 1.0)) {
    throw InvalidArgument(p + ".reference_move_probability = " + std::to_string(a.reference_move_probability) +
                          " must be in [0, 1]");
  }
  if (!(a.decay_weight >= 0.0) || !std::isfinite(a.decay_weight)) {
    throw InvalidArgument(p + ".decay_weight = " + std::to_string(a.decay_weight) + " must be finite and >= 0");
  }
}

CommandAnnealer::CommandAnnealer(const CoupledDynamics& dyn, std::size_t n_steps, const std::vector<PairState>& x0,
                                 const std::vector<double>& targets, double tol_theta_rad, double tol_rate_rad_s,
                                 const AnnealingSettings& settings, std::vector<std::size_t> arrival_steps)
    : n_(dyn.satellite_count()), steps_(n_steps), settings_(settings), arrival_(std::move(arrival_steps)) {
  if (n_steps == 0 || n_steps > dyn.steps()) {
    throw InvalidArgument("annealer: n_steps = " + std::to_string(n_steps) + " must be in [1, " +
                          std::to_string(dyn.steps()) + "]");
  }
  if (x0.size() != n_ || targets.size() != n_) {
    throw InvalidArgument("annealer: " + std::to_string(x0.size()) + " states and " +
                          std::to_string(targets.size()) + " targets for " + std::to_string(n_) + " pairs");
  }
  if (!(tol_theta_rad > 0.0) || !(tol_rate_rad_s > 0.0)) {
    throw InvalidArgument("annealer: tolerances must be > 0");
  }
  if (arrival_.empty()) arrival_.assign(n_, steps_);
  if (arrival_.size() != n_) {
    throw InvalidArgument("annealer: " + std::to_string(arrival_.size()) + " arrival steps for " +
                          std::to_string(n_) + " pairs");
  }
  for (std::size_t i = 0; i < n_; ++i) {
    if (arrival_[i] == 0 || arrival_[i] > steps_) {
      throw InvalidArgument("annealer: arrival step " + std::to_string(arrival_[i]) + " of pair " +
                            std::to_string(i) + " must be in [1, " + std::to_string(steps_) + "]");
    }
  }
  const double s_theta = 1.0 / tol_theta_rad;
  const double s_rate = 1.0 / tol_rate_rad_s;
  pos_gain_.resize(steps_);
  for (std::size_t k = 0; k < steps_; ++k) {
    pos_gain_[k] = dyn.position_gain(k, steps_) * s_theta;
  }
  rate_gain_ = dyn.rate_gain() * s_rate;
  auth_.assign(n_ + 1, std::vector<double>(steps_));
  for (std::size_t k = 0; k < steps_; ++k) {
    auth_[0][k] = -dyn.reference_authority(k);  // the reference's high drag pulls every pair back (Eq. 6b)
    for (std::size_t i = 0; i < n_; ++i) {
      auth_[1 + i][k] = dyn.satellite_authority(i, k);
    }
  }
  free_theta_.resize(n_);
  free_rate_.resize(n_);
  free_at_.assign(n_, 0.0);
  free_ar_.assign(n_, 0.0);
  arr_gain_.assign(n_, {});
  for (std::size_t i = 0; i < n_; ++i) {
    const PairState f = dyn.free_state(i, x0[i], steps_);
    free_theta_[i] = (f.theta_rad - targets[i]) * s_theta;
    free_rate_[i] = f.theta_dot_rad_s * s_rate;
    if (arrival_[i] < steps_) {
      const PairState fa = dyn.free_state(i, x0[i], arrival_[i]);
      free_at_[i] = (fa.theta_rad - targets[i]) * s_theta;
      free_ar_[i] = fa.theta_dot_rad_s * s_rate;
      arr_gain_[i].resize(arrival_[i]);
      for (std::size_t k = 0; k < arrival_[i]; ++k) arr_gain_[i][k] = dyn.position_gain(k, arrival_[i]) * s_theta;
    }
  }
}

double CommandAnnealer::cost() const { return pair_cost_ + settings_.decay_weight * static_cast<double>(ones_); }

void CommandAnnealer::load(std::vector<CommandRow> u) {
  if (u.size() != n_ + 1) {
    throw InvalidArgument("annealer: " + std::to_string(u.size()) + " command rows, expected " +
                          std::to_string(n_ + 1));
  }
  for (CommandRow& row : u) {
    row.resize(steps_, 0);
  }
  u_ = std::move(u);
  recompute();
}

// The change of pair `i`'s errors when command (row, step) changes by du (row 0: the reference, 1 + i: the pair's
// satellite): Eq. 6 superposition, to n_steps and to the pair's arrival step.
CommandAnnealer::Delta CommandAnnealer::effect(std::size_t i, std::size_t row, std::size_t k, double du) const {
  const double a = du * auth_[row][k];
  Delta d{a * pos_gain_[k], a * rate_gain_, 0.0, 0.0};
  if (k < arrival_[i] && arrival_[i] < steps_) {
    d.at = a * arr_gain_[i][k];
    d.ar = a * rate_gain_;
  }
  return d;
}

double CommandAnnealer::pair_cost(std::size_t i, const Delta& d) const {
  const double t = zt_[i] + d.t, r = zr_[i] + d.r, at = zat_[i] + d.at, ar = zar_[i] + d.ar;
  return t * t + r * r + at * at + ar * ar;
}

// From scratch (also removes the rounding drift of the incremental updates).
void CommandAnnealer::recompute() {
  zt_ = free_theta_;
  zr_ = free_rate_;
  zat_ = free_at_;
  zar_ = free_ar_;
  ones_ = 0;
  for (std::size_t k = 0; k < steps_; ++k) {
    if (u_[0][k] != 0) {
      ++ones_;
      for (std::size_t i = 0; i < n_; ++i) {
        const Delta d = effect(i, 0, k, 1.0);
        zt_[i] += d.t, zr_[i] += d.r, zat_[i] += d.at, zar_[i] += d.ar;
      }
    }
    for (std::size_t i = 0; i < n_; ++i) {
      if (u_[1 + i][k] != 0) {
        ++ones_;
        const Delta d = effect(i, 1 + i, k, 1.0);
        zt_[i] += d.t, zr_[i] += d.r, zat_[i] += d.at, zar_[i] += d.ar;
      }
    }
  }
  pair_cost_ = 0.0;
  bad_ = 0;
  cost_i_.assign(n_, 0.0);
  for (std::size_t i = 0; i < n_; ++i) {
    cost_i_[i] = pair_cost(i, {});
    pair_cost_ += cost_i_[i];
    bad_ += inside(i) ? 0 : 1;
  }
}

std::uint64_t CommandAnnealer::run(std::mt19937_64& rng) {
  if (feasible() || n_ == 0) {
    return 0;
  }
  std::uniform_int_distribution<std::size_t> pick_sat(1, n_);
  std::uniform_int_distribution<std::size_t> pick_step(0, steps_ - 1);
  std::uniform_int_distribution<std::size_t> pick_pair_step(0, steps_ >= 2 ? steps_ - 2 : 0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double k_max = static_cast<double>(settings_.k_max);
  const double p_ref = std::max(settings_.reference_move_probability, 1.0 / static_cast<double>(n_ + 1));
  double best = cost();
  std::vector<CommandRow> best_u = u_;
  std::vector<std::uint8_t> mirror(n_, 0);
  std::vector<Delta> change(n_);
  std::uint64_t it = 0;
  for (; it < settings_.k_max; ++it) {
    const bool shift = steps_ >= 2 && unit(rng) < settings_.shift_probability;
    const std::size_t row = unit(rng) < p_ref ? 0 : pick_sat(rng);
    CommandRow& u = u_[row];
    int d_ones = 0;
    std::size_t k = 0;
    double du = 0.0;  // change of u[k] (a shift moves -du to k + 1)
    if (shift) {
      k = pick_pair_step(rng);
      if (u[k] == u[k + 1]) {
        continue;
      }
      du = static_cast<double>(u[k + 1]) - static_cast<double>(u[k]);
    } else {
      k = pick_step(rng);
      du = u[k] != 0 ? -1.0 : 1.0;
      d_ones = u[k] != 0 ? -1 : 1;
    }
    auto move_effect = [&](std::size_t i) {
      Delta d = effect(i, row, k, du);
      if (shift) d += effect(i, row, k + 1, -du);
      return d;
    };
    const bool compound = row == 0 && !shift;
    double delta = settings_.decay_weight * d_ones;
    if (row == 0) {
      // The reference moves every pair. On a flip (compound move) every satellite may toggle its own command of
      // the same step when that lowers its pair's cost: mirroring the reference cancels the common push for the
      // pairs that do not need it. O(n).
      for (std::size_t i = 0; i < n_; ++i) {
        change[i] = move_effect(i);
        mirror[i] = 0;
        double c = pair_cost(i, change[i]);
        if (compound) {
          const double ds = u_[1 + i][k] != 0 ? -1.0 : 1.0;
          Delta toggled = change[i];
          toggled += effect(i, 1 + i, k, ds);
          const double ct = pair_cost(i, toggled) + settings_.decay_weight * ds;
          if (ct < c) {
            mirror[i] = 1;
            change[i] = toggled;
            c = ct;
          }
        }
        delta += c - cost_i_[i];
      }
    } else {
      const std::size_t i = row - 1;
      change[i] = move_effect(i);
      delta += pair_cost(i, change[i]) - cost_i_[i];
    }
    // Eq. 7.
    if (delta >= 0.0) {
      const double t = settings_.t0 * (1.0 - static_cast<double>(it) / k_max);
      if (!(t > 0.0) || std::exp(-delta / t) < unit(rng)) {
        continue;
      }
    }
    // Accept.
    if (shift) {
      std::swap(u[k], u[k + 1]);
    } else {
      u[k] = u[k] != 0 ? 0 : 1;
    }
    ones_ = static_cast<std::size_t>(static_cast<std::int64_t>(ones_) + d_ones);
    if (row == 0) {
      for (std::size_t i = 0; i < n_; ++i) {
        if (mirror[i] != 0) {
          CommandRow& us = u_[1 + i];
          ones_ = us[k] != 0 ? ones_ - 1 : ones_ + 1;
          us[k] = us[k] != 0 ? 0 : 1;
        }
        apply(i, change[i]);
      }
    } else {
      apply(row - 1, change[row - 1]);
    }
    if (bad_ == 0) {
      recompute();
      if (bad_ == 0) {
        return it + 1;
      }
    }
    if ((it & 1023U) == 0 && cost() < best) {
      best = cost();
      best_u = u_;
    }
  }
  if (cost() > best) {
    load(std::move(best_u));
  } else {
    recompute();
  }
  return it;
}

bool CommandAnnealer::inside(std::size_t i) const {
  return std::abs(zt_[i]) <= 1.0 && std::abs(zr_[i]) <= 1.0 && std::abs(zat_[i]) <= 1.0 && std::abs(zar_[i]) <= 1.0;
}

void CommandAnnealer::apply(std::size_t i, const Delta& d) {
  const bool was = inside(i);
  pair_cost_ -= cost_i_[i];
  zt_[i] += d.t;
  zr_[i] += d.r;
  zat_[i] += d.at;
  zar_[i] += d.ar;
  cost_i_[i] = pair_cost(i, {});
  pair_cost_ += cost_i_[i];
  const bool now = inside(i);
  if (was != now) {
    bad_ = now ? bad_ - 1 : bad_ + 1;
  }
}

}  // namespace dragfleet::command_gen
