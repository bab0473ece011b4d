#include "command_gen/coupled_reachability.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "astro/core/errors.hpp"

namespace dragfleet::command_gen {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The final-state contribution of one row of duties at step n: sum_k u_k a_k (position_gain(k, n), rate_gain),
// for whole-step (0/1) and fractional rows alike.
template <class Duty>
PairState row_contribution(const CoupledDynamics& dyn, const std::vector<Duty>& duties,
                           const std::vector<double>& authority, std::size_t n) {
  PairState c;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = static_cast<double>(duties[k]) * authority[k];
    c.theta_rad += a * dyn.position_gain(k, n);
    c.theta_dot_rad_s += a * dyn.rate_gain();
  }
  return c;
}

// Relaxed reachable set of one row (satellite or reference) at step N: prefix sums of rate capacity c_k = a_k dt
// and position p_k = a_k position_gain(k, N).
class RowReach {
 public:
  RowReach(const CoupledDynamics& dyn, const std::vector<double>& authority, std::size_t n) {
    rate_.assign(n + 1, 0.0);
    pos_.assign(n + 1, 0.0);
    ratio_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double c = authority[k] * dyn.rate_gain();
      rate_[k + 1] = rate_[k] + c;
      pos_[k + 1] = pos_[k] + authority[k] * dyn.position_gain(k, n);
      ratio_[k] = dyn.position_gain(k, n) / dyn.rate_gain();
    }
  }
  [[nodiscard]] double max_rate() const { return rate_.back(); }
  // Largest position sum for a rate sum v: fill from the first step.
  [[nodiscard]] double upper(double v) const {
    v = std::clamp(v, 0.0, max_rate());
    const auto it = std::upper_bound(rate_.begin(), rate_.end(), v);
    const auto k = static_cast<std::size_t>(it - rate_.begin()) - 1;  // rate_[k] <= v
    if (k >= ratio_.size()) {
      return pos_.back();
    }
    return pos_[k] + (v - rate_[k]) * ratio_[k];
  }
  // Smallest position sum for a rate sum v: fill from the last step.
  [[nodiscard]] double lower(double v) const {
    v = std::clamp(v, 0.0, max_rate());
    const double total = max_rate();
    // Complement: the steps NOT used carry rate total - v and are the earliest ones.
    return pos_.back() - upper(total - v);
  }

 private:
  std::vector<double> rate_;
  std::vector<double> pos_;
  std::vector<double> ratio_;
};

struct Evaluation {
  double gap = kInf;
  double lo = -kInf;
  double hi = kInf;
};

class CoupledFeasibility {
 public:
  CoupledFeasibility(const CoupledDynamics& dyn, std::size_t n, const std::vector<PairState>& x0,
                     const std::vector<double>& targets, double tol_theta, double tol_rate)
      : tol_theta_(tol_theta), tol_rate_(tol_rate), ref_(dyn, ref_row(dyn, n), n) {
    const std::size_t m = dyn.satellite_count();
    if (x0.size() != m || targets.size() != m) {
      throw InvalidArgument("coupled reachability: " + std::to_string(x0.size()) + " states and " +
                            std::to_string(targets.size()) + " targets for " + std::to_string(m) + " pairs");
    }
    std::vector<double> row(n);
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t k = 0; k < n; ++k) {
        row[k] = dyn.satellite_authority(i, k);
      }
      sats_.emplace_back(dyn, row, n);
      const PairState f = dyn.free_state(i, x0[i], n);
      x_need_.push_back(targets[i] - f.theta_rad);
      rate0_.push_back(f.theta_dot_rad_s);  // the free rate at N (drift included)
    }
    // Domain of W_rate: the reference's own range and every pair's v_i = W_rate - rate0_i in [0, Vmax_i].
    w_lo_ = 0.0;
    w_hi_ = ref_.max_rate();
    for (std::size_t i = 0; i < m; ++i) {
      w_lo_ = std::max(w_lo_, rate0_[i] - tol_rate_);
      w_hi_ = std::min(w_hi_, rate0_[i] + sats_[i].max_rate() + tol_rate_);
    }
  }

  [[nodiscard]] bool domain_empty() const { return w_lo_ > w_hi_; }
  [[nodiscard]] double w_lo() const { return w_lo_; }
  [[nodiscard]] double w_hi() const { return w_hi_; }

  // Intersection of the W_theta intervals at W_rate = w.
  [[nodiscard]] Evaluation evaluate(double w) const {
    Evaluation e;
    e.lo = ref_.lower(w);
    e.hi = ref_.upper(w);
    for (std::size_t i = 0; i < sats_.size(); ++i) {
      const double v_lo = w - rate0_[i] - tol_rate_;
      const double v_hi = w - rate0_[i] + tol_rate_;
      // S_theta in [L(v_lo), U(v_hi)] must equal x_need + W_theta (within tol_theta).
      e.lo = std::max(e.lo, sats_[i].lower(v_lo) - x_need_[i] - tol_theta_);
      e.hi = std::min(e.hi, sats_[i].upper(v_hi) - x_need_[i] + tol_theta_);
    }
    e.gap = e.lo - e.hi;
    return e;
  }

  // Golden-section search of the convex gap over the domain.
  [[nodiscard]] std::pair<double, Evaluation> minimise() const {
    double a = w_lo_;
    double b = w_hi_;
    constexpr double kPhi = 0.6180339887498949;
    double c = b - kPhi * (b - a);
    double d = a + kPhi * (b - a);
    Evaluation ec = evaluate(c);
    Evaluation ed = evaluate(d);
    for (int it = 0; it < 200 && b - a > 1e-16 * (std::abs(a) + std::abs(b)) + 1e-30; ++it) {
      if (ec.gap <= ed.gap) {
        b = d;
        d = c;
        ed = ec;
        c = b - kPhi * (b - a);
        ec = evaluate(c);
      } else {
        a = c;
        c = d;
        ec = ed;
        d = a + kPhi * (b - a);
        ed = evaluate(d);
      }
    }
    const double w = 0.5 * (a + b);
    return {w, evaluate(w)};
  }

 private:
  static std::vector<double> ref_row(const CoupledDynamics& dyn, std::size_t n) {
    std::vector<double> row(n);
    for (std::size_t k = 0; k < n; ++k) {
      row[k] = dyn.reference_authority(k);
    }
    return row;
  }

  double tol_theta_;
  double tol_rate_;
  RowReach ref_;
  std::vector<RowReach> sats_;
  std::vector<double> x_need_;
  std::vector<double> rate0_;
  double w_lo_ = 0.0;
  double w_hi_ = 0.0;
};

}  // namespace

CommonContribution find_common_contribution(const CoupledDynamics& dynamics, std::size_t n_steps,
                                            const std::vector<PairState>& initial,
                                            const std::vector<double>& targets_rad, double tol_theta_rad,
                                            double tol_rate_rad_s, double bias) {
  if (n_steps == 0 || n_steps > dynamics.steps()) {
    throw InvalidArgument("coupled reachability: n_steps = " + std::to_string(n_steps) + " must be in [1, " +
                          std::to_string(dynamics.steps()) + "]");
  }
  CommonContribution out;
  const CoupledFeasibility f(dynamics, n_steps, initial, targets_rad, tol_theta_rad, tol_rate_rad_s);
  if (f.domain_empty()) {
    out.gap_rad = kInf;
    return out;
  }
  const auto [w, e] = f.minimise();
  out.w_rate_rad_s = w;
  out.gap_rad = e.gap;
  out.feasible = e.gap <= 0.0;
  out.w_theta_rad = out.feasible ? 0.5 * (e.lo + e.hi) : e.lo;
  if (out.feasible && bias >= 0.0) {
    // Ends of the feasible W_rate interval (the gap is convex, <= 0 between them), by bisection.
    auto edge = [&f](double outside, double inside_w) {
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (outside + inside_w);
        (f.evaluate(mid).gap <= 0.0 ? inside_w : outside) = mid;
      }
      return inside_w;
    };
    const double w1 = f.evaluate(f.w_lo()).gap <= 0.0 ? f.w_lo() : edge(f.w_lo(), w);
    const double w2 = f.evaluate(f.w_hi()).gap <= 0.0 ? f.w_hi() : edge(f.w_hi(), w);
    const double wb = w1 + std::min(bias, 1.0) * (w2 - w1);
    const Evaluation eb = f.evaluate(wb);
    if (eb.gap <= 0.0) {
      out.w_rate_rad_s = wb;
      out.gap_rad = eb.gap;
      out.w_theta_rad = eb.lo + std::min(bias, 1.0) * (eb.hi - eb.lo);
    }
  }
  return out;
}

std::size_t coupled_lower_bound_steps(const CoupledDynamics& dynamics, const std::vector<PairState>& initial,
                                      const std::vector<double>& targets_rad, std::size_t n_min, std::size_t n_max) {
  n_min = std::max<std::size_t>(n_min, 1);
  n_max = std::min(n_max, dynamics.steps());
  if (n_min > n_max) {
    return n_max + 1;
  }
  // A rounding-level tolerance: 1e-12 rad and 1e-18 rad/s.
  auto feasible = [&](std::size_t n) {
    return find_common_contribution(dynamics, n, initial, targets_rad, 1e-12, 1e-18).feasible;
  };
  if (!feasible(n_max)) {
    return n_max + 1;
  }
  std::size_t lo = n_min;
  std::size_t hi = n_max;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (feasible(mid)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo;
}

std::vector<std::uint8_t> single_window(const CoupledDynamics& dynamics, const std::vector<double>& authority,
                                        std::size_t n_steps, double x_rad, double v_rad_s, double tol_theta_rad,
                                        double tol_rate_rad_s) {
  std::vector<double> rate(n_steps + 1, 0.0);
  std::vector<double> pos(n_steps + 1, 0.0);
  for (std::size_t k = 0; k < n_steps; ++k) {
    rate[k + 1] = rate[k] + authority[k] * dynamics.rate_gain();
    pos[k + 1] = pos[k] + authority[k] * dynamics.position_gain(k, n_steps);
  }
  std::size_t best_s = 0;
  std::size_t best_e = 0;
  double best =
      (x_rad / tol_theta_rad) * (x_rad / tol_theta_rad) + (v_rad_s / tol_rate_rad_s) * (v_rad_s / tol_rate_rad_s);
  for (std::size_t s = 0; s < n_steps; ++s) {
    // Window [s, e): the rate sum closest to v, and its neighbour.
    const double want = rate[s] + v_rad_s;
    const auto it = std::lower_bound(rate.begin() + static_cast<std::ptrdiff_t>(s), rate.end(), want);
    const auto e_hi = static_cast<std::size_t>(it - rate.begin());
    for (std::size_t e : {e_hi == 0 ? std::size_t{0} : e_hi - 1, e_hi}) {
      if (e <= s || e > n_steps) {
        continue;
      }
      const double dv = (rate[e] - rate[s] - v_rad_s) / tol_rate_rad_s;
      const double dx = (pos[e] - pos[s] - x_rad) / tol_theta_rad;
      const double err = dv * dv + dx * dx;
      if (err < best) {
        best = err;
        best_s = s;
        best_e = e;
      }
    }
  }
  std::vector<std::uint8_t> row(n_steps, 0);
  for (std::size_t k = best_s; k < best_e; ++k) {
    row[k] = 1;
  }
  return row;
}

std::vector<std::uint8_t> fit_row(const CoupledDynamics& dynamics, const std::vector<double>& authority,
                                  std::size_t n_steps, double x_rad, double v_rad_s, double tol_theta_rad,
                                  double tol_rate_rad_s, int max_passes) {
  std::vector<std::uint8_t> row =
      single_window(dynamics, authority, n_steps, x_rad, v_rad_s, tol_theta_rad, tol_rate_rad_s);
  // Normalised contribution of each step.
  std::vector<double> gx(n_steps);
  std::vector<double> gv(n_steps);
  double ex = -x_rad / tol_theta_rad;
  double ev = -v_rad_s / tol_rate_rad_s;
  for (std::size_t k = 0; k < n_steps; ++k) {
    gx[k] = authority[k] * dynamics.position_gain(k, n_steps) / tol_theta_rad;
    gv[k] = authority[k] * dynamics.rate_gain() / tol_rate_rad_s;
    if (row[k] != 0) {
      ex += gx[k];
      ev += gv[k];
    }
  }
  // Inside the box first (excess beyond 0.8 of it weighs 100 times more), then as close as possible.
  auto err = [](double x, double v) {
    const double ox = std::max(0.0, std::abs(x) - 0.8);
    const double ov = std::max(0.0, std::abs(v) - 0.8);
    return 100.0 * (ox * ox + ov * ov) + x * x + v * v;
  };
  // Rate first: while a single step moves the rate error closer to zero, add (or remove) the step that does so with
  // the smallest position gain, i.e. the latest one, which disturbs the position least.
  for (int pass = 0; pass < static_cast<int>(n_steps); ++pass) {
    std::size_t pick = n_steps;
    for (std::size_t k = n_steps; k-- > 0;) {
      const bool can = ev < 0.0 ? row[k] == 0 : row[k] != 0;
      if (can && gv[k] > 0.0 && std::abs(ev + (ev < 0.0 ? gv[k] : -gv[k])) < std::abs(ev)) {
        pick = k;
        break;
      }
    }
    if (pick == n_steps) {
      break;
    }
    const double sign = row[pick] == 0 ? 1.0 : -1.0;
    row[pick] = row[pick] == 0 ? 1 : 0;
    ex += sign * gx[pick];
    ev += sign * gv[pick];
  }
  // Free steps sorted by position gain, for the move search.
  for (int pass = 0; pass < max_passes; ++pass) {
    const double current = err(ex, ev);
    double best = current;
    int kind = -1;
    std::size_t best_p = 0;
    std::size_t best_q = 0;
    std::vector<std::pair<double, std::size_t>> free_steps;
    for (std::size_t k = 0; k < n_steps; ++k) {
      if (row[k] == 0) {
        free_steps.emplace_back(gx[k], k);
        const double e = err(ex + gx[k], ev + gv[k]);
        if (e < best) {
          best = e;
          kind = 0;
          best_q = k;
        }
      } else {
        const double e = err(ex - gx[k], ev - gv[k]);
        if (e < best) {
          best = e;
          kind = 1;
          best_p = k;
        }
      }
    }
    std::sort(free_steps.begin(), free_steps.end());
    // Move p -> q: the position change gx[q] - gx[p] should be about -ex; look up the free steps nearest to
    // gx[p] - ex in position gain.
    for (std::size_t p = 0; p < n_steps && !free_steps.empty(); ++p) {
      if (row[p] == 0) {
        continue;
      }
      const double want = gx[p] - ex;
      const auto it = std::lower_bound(free_steps.begin(), free_steps.end(), std::make_pair(want, std::size_t{0}));
      for (auto c = it == free_steps.begin() ? it : it - 1; c != free_steps.end() && c <= it + 1; ++c) {
        const std::size_t q = c->second;
        const double e = err(ex - gx[p] + gx[q], ev - gv[p] + gv[q]);
        if (e < best) {
          best = e;
          kind = 2;
          best_p = p;
          best_q = q;
        }
      }
    }
    if (kind < 0 || best >= current) {
      break;
    }
    if (kind == 0 || kind == 2) {
      row[best_q] = 1;
      ex += gx[best_q];
      ev += gv[best_q];
    }
    if (kind == 1 || kind == 2) {
      row[best_p] = 0;
      ex -= gx[best_p];
      ev -= gv[best_p];
    }
  }
  return row;
}

std::vector<std::vector<std::uint8_t>> coupled_window_schedule(const CoupledDynamics& dyn, std::size_t n_star,
                                                               const std::vector<PairState>& x0,
                                                               const std::vector<double>& targets, double tol_theta,
                                                               double tol_rate, double bias) {
  const std::size_t n = x0.size();
  std::vector<double> ref_auth(n_star);
  std::vector<std::vector<double>> sat_auth(n, std::vector<double>(n_star));
  double a_max = 0.0;
  for (std::size_t k = 0; k < n_star; ++k) {
    ref_auth[k] = dyn.reference_authority(k);
    a_max = std::max(a_max, ref_auth[k]);
    for (std::size_t i = 0; i < n; ++i) {
      sat_auth[i][k] = dyn.satellite_authority(i, k);
      a_max = std::max(a_max, sat_auth[i][k]);
    }
  }
  const double tol_rate_aim = std::max(0.0, tol_rate - 0.5 * a_max * dyn.rate_gain());
  CommonContribution w = find_common_contribution(dyn, n_star, x0, targets, 0.5 * tol_theta, tol_rate_aim, bias);
  if (!w.feasible) {
    w = find_common_contribution(dyn, n_star, x0, targets, 0.0, 0.0);
  }
  // The reference row is rounded to whole steps too, which moves every pair's need; a few aims around W are
  // tried (half a reference step in rate, half the box in angle) and the one that leaves the fewest pairs
  // outside their box is kept.
  double r_mean = 0.0;
  for (const double r : ref_auth) {
    r_mean += r / static_cast<double>(n_star);
  }
  const double d_rate = 0.5 * r_mean * dyn.rate_gain();
  const double d_theta = 0.5 * tol_theta;
  std::vector<std::vector<std::uint8_t>> best;
  double best_score = std::numeric_limits<double>::infinity();
  for (int cand = 0; cand < 9; ++cand) {
    const double aim_rate = w.w_rate_rad_s + d_rate * static_cast<double>(cand % 3 == 0 ? 0 : (cand % 3 == 1 ? -1 : 1));
    const double aim_theta =
        w.w_theta_rad + d_theta * static_cast<double>(cand / 3 == 0 ? 0 : (cand / 3 == 1 ? -1 : 1));
    std::vector<std::vector<std::uint8_t>> u(n + 1);
    u[0] = fit_row(dyn, ref_auth, n_star, aim_theta, std::max(0.0, aim_rate), tol_theta, tol_rate);
    // The contribution the whole-step reference row actually makes.
    const PairState w_row = row_contribution(dyn, u[0], ref_auth, n_star);
    const double w_theta = w_row.theta_rad;
    const double w_rate = w_row.theta_dot_rad_s;
    double score = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const PairState f = dyn.free_state(i, x0[i], n_star);
      const double need_x = targets[i] - f.theta_rad + w_theta;
      const double need_v = -f.theta_dot_rad_s + w_rate;
      u[1 + i] = fit_row(dyn, sat_auth[i], n_star, need_x, need_v, tol_theta, tol_rate);
      const PairState got = row_contribution(dyn, u[1 + i], sat_auth[i], n_star);
      const double got_x = got.theta_rad;
      const double got_v = got.theta_dot_rad_s;
      const double ox = std::max(0.0, std::abs(got_x - need_x) / tol_theta - 1.0);
      const double ov = std::max(0.0, std::abs(got_v - need_v) / tol_rate - 1.0);
      score += (ox > 0.0 || ov > 0.0 ? 1.0 : 0.0) + ox * ox + ov * ov;
    }
    if (score < best_score) {
      best_score = score;
      best = std::move(u);
    }
    if (best_score == 0.0) {
      break;
    }
  }
  return best;
}

namespace {

// Cumulative rate and position capacity of a row as continuous functions of the position s in step units:
// R(s) = sum of a_k dt over the covered part of [0, s], P(s) likewise with a_k g_k (g_k = position_gain(k, N)).
class ContinuousRow {
 public:
  ContinuousRow(const CoupledDynamics& dyn, const std::vector<double>& authority, std::size_t n)
      : n_(n), c_(n), p_(n), rate_(n + 1, 0.0), pos_(n + 1, 0.0) {
    for (std::size_t k = 0; k < n; ++k) {
      c_[k] = authority[k] * dyn.rate_gain();
      p_[k] = authority[k] * dyn.position_gain(k, n);
      rate_[k + 1] = rate_[k] + c_[k];
      pos_[k + 1] = pos_[k] + p_[k];
    }
  }
  [[nodiscard]] std::size_t steps() const { return n_; }
  [[nodiscard]] double max_rate() const { return rate_.back(); }
  [[nodiscard]] double rate(double s) const { return at(rate_, c_, s); }
  [[nodiscard]] double position(double s) const { return at(pos_, p_, s); }
  // Smallest s in [0, N] with R(s) >= r (r clamped to [0, R(N)]).
  [[nodiscard]] double rate_inverse(double r) const {
    r = std::clamp(r, 0.0, max_rate());
    const auto it = std::lower_bound(rate_.begin(), rate_.end(), r);
    auto k = static_cast<std::size_t>(it - rate_.begin());  // rate_[k] >= r
    if (k == 0) return 0.0;
    --k;  // rate_[k] < r <= rate_[k + 1]
    return static_cast<double>(k) + (c_[k] > 0.0 ? std::min(1.0, (r - rate_[k]) / c_[k]) : 1.0);
  }

 private:
  [[nodiscard]] double at(const std::vector<double>& cum, const std::vector<double>& per, double s) const {
    s = std::clamp(s, 0.0, static_cast<double>(n_));
    const auto k = std::min(static_cast<std::size_t>(s), n_ == 0 ? 0 : n_ - 1);
    if (n_ == 0) return 0.0;
    return cum[k] + (s - static_cast<double>(k)) * per[k];
  }
  std::size_t n_;
  std::vector<double> c_, p_, rate_, pos_;
};

std::vector<double> block_duties(std::size_t n, double sigma, double tau) {
  std::vector<double> d(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double lo = std::max(sigma, static_cast<double>(k));
    const double hi = std::min(tau, static_cast<double>(k + 1));
    d[k] = std::clamp(hi - lo, 0.0, 1.0);
  }
  return d;
}

}  // namespace

std::vector<double> duty_window(const CoupledDynamics& dynamics, const std::vector<double>& authority,
                                std::size_t n_steps, double x_rad, double v_rad_s) {
  if (authority.size() < n_steps) {
    throw InvalidArgument("duty_window: " + std::to_string(authority.size()) + " authority values for " +
                          std::to_string(n_steps) + " steps");
  }
  const ContinuousRow row(dynamics, authority, n_steps);
  const double v = std::clamp(v_rad_s, 0.0, row.max_rate());
  if (v <= 0.0 || n_steps == 0) return std::vector<double>(n_steps, 0.0);
  // Block [sigma, tau(sigma)] with R(tau) - R(sigma) = v; its position sum decreases in sigma.
  const double r_sigma_max = row.max_rate() - v;
  auto block = [&](double r_sigma) {
    const double sigma = row.rate_inverse(r_sigma);
    const double tau = row.rate_inverse(r_sigma + v);
    return std::pair<double, double>{sigma, tau};
  };
  auto position_of = [&](double r_sigma) {
    const auto [sigma, tau] = block(r_sigma);
    return row.position(tau) - row.position(sigma);
  };
  // Bisection on the rate already accumulated before the block start (monotone in sigma, and free of the flat
  // stretches of zero-authority steps).
  double lo = 0.0;          // earliest block: largest position
  double hi = r_sigma_max;  // latest block: smallest position
  if (position_of(lo) <= x_rad) {
    hi = lo;
  } else if (position_of(hi) >= x_rad) {
    lo = hi;
  } else {
    for (int it = 0; it < 200 && hi - lo > 1e-15 * row.max_rate(); ++it) {
      const double mid = 0.5 * (lo + hi);
      (position_of(mid) > x_rad ? lo : hi) = mid;
    }
  }
  const auto [sigma, tau] = block(0.5 * (lo + hi));
  return block_duties(n_steps, sigma, tau);
}

namespace {

// Pair i's binary row with its arrival at step m < n_star against the reference's row u_ref (n_star entries): the
// head [0, m) fitted (fit_row) to put the pair on its target with zero rate at m, then the tail [m, n_star) fitted to
// hold it there: it realises what the reference's tail (and the drift) take away by n_star (fit_row on the tail
// alone: the gains of Eq. 6 depend only on the steps to the end). Matching both the rate and the position sum of the
// reference's tail window puts the satellite's window about where the reference's is, so the pair also stays near
// its slot in between. (Mirroring u_ref instead left the pair the difference of the two authorities over the
// reference's window: 5-3400 times the box at n_star in the test of refit_for_arrival_steps.)
struct ArrivalFit {
  const CoupledDynamics& dyn;
  std::size_t i;
  std::size_t n_star;
  PairState x0;
  double target;
  double tol_theta;
  double tol_rate;
  const std::vector<std::uint8_t>& u_ref;
  const std::vector<double>& ref_auth;  // r_k over [0, n_star), shared by every pair
  std::vector<double> sat_auth;

  ArrivalFit(const CoupledDynamics& d, std::size_t pair, std::size_t steps, const PairState& initial, double t,
             double tt, double tr, const std::vector<std::uint8_t>& reference_row,
             const std::vector<double>& reference_authority)
      : dyn(d), i(pair), n_star(steps), x0(initial), target(t), tol_theta(tt), tol_rate(tr), u_ref(reference_row),
        ref_auth(reference_authority), sat_auth(steps) {
    for (std::size_t k = 0; k < steps; ++k) sat_auth[k] = d.satellite_authority(pair, k);
  }

  // The pair's errors at step `at` under `row`, normalised by the tolerances (Eq. 6 superposition: free + S_i - W).
  [[nodiscard]] PairState error_at(const std::vector<std::uint8_t>& row, std::size_t at) const {
    const PairState f = dyn.free_state(i, x0, at);
    const PairState s = row_contribution(dyn, row, sat_auth, at);
    const PairState w = row_contribution(dyn, u_ref, ref_auth, at);
    return {(f.theta_rad + s.theta_rad - w.theta_rad - target) / tol_theta,
            (f.theta_dot_rad_s + s.theta_dot_rad_s - w.theta_dot_rad_s) / tol_rate};
  }
  // The pair's share of the annealer's cost with its arrival at m: the squared normalised errors at m and n_star.
  [[nodiscard]] double cost(const std::vector<std::uint8_t>& row, std::size_t m) const {
    const PairState a = error_at(row, m);
    const PairState b = error_at(row, n_star);
    return a.theta_rad * a.theta_rad + a.theta_dot_rad_s * a.theta_dot_rad_s + b.theta_rad * b.theta_rad +
           b.theta_dot_rad_s * b.theta_dot_rad_s;
  }
  [[nodiscard]] std::vector<std::uint8_t> row(std::size_t m) const {
    const PairState f = dyn.free_state(i, x0, m);
    const PairState w = row_contribution(dyn, u_ref, ref_auth, m);
    const std::vector<double> head_auth(sat_auth.begin(), sat_auth.begin() + static_cast<std::ptrdiff_t>(m));
    std::vector<std::uint8_t> out = fit_row(dyn, head_auth, m, target - f.theta_rad + w.theta_rad,
                                            -f.theta_dot_rad_s + w.theta_dot_rad_s, tol_theta, tol_rate);
    out.resize(n_star, 0);
    const PairState e = error_at(out, n_star);
    const std::vector<double> tail_auth(sat_auth.begin() + static_cast<std::ptrdiff_t>(m), sat_auth.end());
    const std::vector<std::uint8_t> tail =
        fit_row(dyn, tail_auth, n_star - m, -e.theta_rad * tol_theta, -e.theta_dot_rad_s * tol_rate, tol_theta,
                tol_rate);
    for (std::size_t k = m; k < n_star; ++k) out[k] = tail[k - m];
    return out;
  }
};

}  // namespace

std::size_t refit_for_arrival_steps(const CoupledDynamics& dyn, std::size_t n_star, const std::vector<PairState>& x0,
                                    const std::vector<double>& targets, double tol_theta, double tol_rate,
                                    const std::vector<std::size_t>& arrival_steps,
                                    std::vector<std::vector<std::uint8_t>>& u) {
  if (u.size() != x0.size() + 1 || targets.size() != x0.size() || arrival_steps.size() != x0.size()) {
    throw InvalidArgument("refit_for_arrival_steps: " + std::to_string(u.size()) + " rows, " +
                          std::to_string(x0.size()) + " states, " + std::to_string(targets.size()) + " targets and " +
                          std::to_string(arrival_steps.size()) + " arrival steps");
  }
  if (n_star == 0 || n_star > dyn.steps()) {
    throw InvalidArgument("refit_for_arrival_steps: n_star = " + std::to_string(n_star) + " must be in [1, " +
                          std::to_string(dyn.steps()) + "]");
  }
  for (auto& row : u) row.resize(n_star, 0);
  std::vector<double> ref_auth(n_star);
  for (std::size_t k = 0; k < n_star; ++k) ref_auth[k] = dyn.reference_authority(k);
  std::size_t replaced = 0;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    const std::size_t m = arrival_steps[i];
    if (m == 0 || m >= n_star) continue;
    const ArrivalFit fit(dyn, i, n_star, x0[i], targets[i], tol_theta, tol_rate, u[0], ref_auth);
    std::vector<std::uint8_t> row = fit.row(m);
    if (fit.cost(row, m) < fit.cost(u[1 + i], m)) {
      u[1 + i] = std::move(row);
      ++replaced;
    }
  }
  return replaced;
}

namespace {

// Satellite i's row over [0, n) for the reference row u_ref (>= n entries): its pair at target_i with the rate of
// the reference at step n (see coupled_duty_schedule).
std::vector<double> satellite_duty_row(const CoupledDynamics& dyn, std::size_t i, const PairState& x0, double target,
                                       const std::vector<double>& u_ref, std::size_t n) {
  std::vector<double> ref_auth(n);
  std::vector<double> sat_auth(n);
  std::vector<double> spare_auth(n);
  for (std::size_t k = 0; k < n; ++k) {
    ref_auth[k] = dyn.reference_authority(k);
    sat_auth[k] = dyn.satellite_authority(i, k);
    spare_auth[k] = sat_auth[k] * (1.0 - u_ref[k]);
  }
  // The contribution the reference row actually makes over [0, n).
  const PairState w = row_contribution(dyn, u_ref, ref_auth, n);
  const PairState f = dyn.free_state(i, x0, n);
  const double need_x = target - f.theta_rad + w.theta_rad;
  const double need_v = -f.theta_dot_rad_s + w.theta_dot_rad_s;
  // Mirror first: a satellite that needs at least what the reference's row would give it flies that row (its
  // pair then feels nothing while the reference fires) plus one block of its own in the spare duty 1 - u_ref,k.
  // Any realisation meets the final state; this one keeps the pair's rate from swinging inside the horizon,
  // which a block placed away from the reference's block would do (sin-105 station keeping: +-0.05 deg/day
  // swings of half the fleet around a reference firing).
  const PairState mirror = row_contribution(dyn, u_ref, sat_auth, n);
  if (w.theta_dot_rad_s > 0.0 && need_v >= mirror.theta_dot_rad_s) {
    const std::vector<double> extra =
        duty_window(dyn, spare_auth, n, need_x - mirror.theta_rad, need_v - mirror.theta_dot_rad_s);
    std::vector<double> row(n);
    for (std::size_t k = 0; k < n; ++k) row[k] = std::clamp(u_ref[k] + extra[k] * (1.0 - u_ref[k]), 0.0, 1.0);
    const PairState got = row_contribution(dyn, row, sat_auth, n);
    // Accept when it realises the need (to rounding); otherwise the single block below does.
    const double scale_x = std::abs(need_x) + std::abs(mirror.theta_rad) + 1e-12;
    const double scale_v = std::abs(need_v) + std::abs(mirror.theta_dot_rad_s) + 1e-18;
    if (std::abs(got.theta_rad - need_x) <= 1e-9 * scale_x &&
        std::abs(got.theta_dot_rad_s - need_v) <= 1e-9 * scale_v) {
      return row;
    }
  }
  return duty_window(dyn, sat_auth, n, need_x, need_v);
}

// Pair i's state at step n under its row and the reference's row (Eq. 6, superposition of the rows).
PairState pair_state_at(const CoupledDynamics& dyn, std::size_t i, const PairState& x0, const std::vector<double>& row,
                        const std::vector<double>& u_ref, std::size_t n) {
  std::vector<double> ref_auth(n);
  std::vector<double> sat_auth(n);
  for (std::size_t k = 0; k < n; ++k) {
    ref_auth[k] = dyn.reference_authority(k);
    sat_auth[k] = dyn.satellite_authority(i, k);
  }
  const PairState f = dyn.free_state(i, x0, n);
  const PairState s = row_contribution(dyn, row, sat_auth, n);
  const PairState w = row_contribution(dyn, u_ref, ref_auth, n);
  return {f.theta_rad + s.theta_rad - w.theta_rad, f.theta_dot_rad_s + s.theta_dot_rad_s - w.theta_dot_rad_s};
}

}  // namespace

std::vector<std::vector<double>> coupled_duty_schedule(const CoupledDynamics& dyn, std::size_t n_star,
                                                       const std::vector<PairState>& x0,
                                                       const std::vector<double>& targets, double tol_theta,
                                                       double tol_rate, double bias) {
  const std::size_t n = x0.size();
  // The rows are realised with their rate sums exact, so W is searched with a zero rate tolerance: a rate
  // tolerance would let W rely on position freedom (tol_rate * N dt) that an exact-rate row does not have.
  (void)tol_rate;
  CommonContribution w = find_common_contribution(dyn, n_star, x0, targets, tol_theta, 0.0, bias);
  if (!w.feasible) {
    w = find_common_contribution(dyn, n_star, x0, targets, 0.0, 0.0);
  }
  std::vector<double> ref_auth(n_star);
  for (std::size_t k = 0; k < n_star; ++k) ref_auth[k] = dyn.reference_authority(k);
  std::vector<std::vector<double>> u(n + 1);
  u[0] = duty_window(dyn, ref_auth, n_star, w.w_theta_rad, w.w_rate_rad_s);
  for (std::size_t i = 0; i < n; ++i) u[1 + i] = satellite_duty_row(dyn, i, x0[i], targets[i], u[0], n_star);
  return u;
}

std::vector<std::size_t> advance_arrivals(const CoupledDynamics& dyn, std::size_t n_star,
                                          const std::vector<PairState>& x0, const std::vector<double>& targets,
                                          double tol_theta_rad, double tol_rate_rad_s,
                                          std::vector<std::vector<double>>& u) {
  const std::size_t n = x0.size();
  if (u.size() != n + 1 || targets.size() != n) {
    throw InvalidArgument("advance_arrivals: " + std::to_string(u.size()) + " rows, " + std::to_string(x0.size()) +
                          " states and " + std::to_string(targets.size()) + " targets");
  }
  std::vector<std::size_t> arrival(n, n_star);
  const std::vector<double>& u_ref = u[0];
  for (std::size_t i = 0; i < n; ++i) {
    // Pair i on its target at step m to 1e-6 of the tolerances (the rows are exact to rounding).
    auto row_at = [&](std::size_t m, std::vector<double>& row) {
      row = satellite_duty_row(dyn, i, x0[i], targets[i], u_ref, m);
      const PairState e = pair_state_at(dyn, i, x0[i], row, u_ref, m);
      return std::abs(e.theta_rad - targets[i]) <= 1e-6 * tol_theta_rad &&
             std::abs(e.theta_dot_rad_s) <= 1e-6 * tol_rate_rad_s;
    };
    // Earliest exact arrival by bisection (feasibility grows with m as the pair can wait; where the reference's
    // row breaks that, the step found is still feasible, only perhaps not the earliest).
    std::vector<double> row;
    std::vector<double> best;
    std::size_t lo = 1;
    std::size_t hi = n_star;
    std::size_t found = n_star + 1;
    while (lo <= hi && lo <= n_star) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (row_at(mid, row)) {
        found = mid;
        best = row;
        if (mid == 1) break;
        hi = mid - 1;
      } else {
        lo = mid + 1;
      }
    }
    if (found >= n_star) continue;
    // After its arrival the satellite mirrors the reference: the pair holds (exactly when both authorities are
    // equal) and must still be inside the tolerances at n_star, or it keeps the fleet arrival.
    std::vector<double> full(n_star);
    for (std::size_t k = 0; k < n_star; ++k) full[k] = k < found ? best[k] : u_ref[k];
    const PairState e = pair_state_at(dyn, i, x0[i], full, u_ref, n_star);
    if (std::abs(e.theta_rad - targets[i]) <= tol_theta_rad && std::abs(e.theta_dot_rad_s) <= tol_rate_rad_s) {
      u[1 + i] = std::move(full);
      arrival[i] = found;
    }
  }
  return arrival;
}

}  // namespace dragfleet::command_gen
