#include "controller/phasing_time_prediction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include "allocator/authority_profile.hpp"
#include "allocator/bottleneck_assignment.hpp"
#include "allocator/flip_flop.hpp"
#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::controller {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Standard normal draws by Box-Muller from the raw 64-bit generator (the same sequence on every standard library).
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed ^ 0x9E3779B97F4A7C15ULL) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    // u1 in (0, 1], u2 in [0, 1), 53-bit resolution
    const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(astro::constants::kTwoPi * u2);
    has_spare_ = true;
    return r * std::cos(astro::constants::kTwoPi * u2);
  }

 private:
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

void check_profile(const std::vector<double>& a, const std::string& field) {
  if (a.empty()) throw InvalidArgument("phasing time prediction: " + field + " is empty");
  for (const double x : a) {
    if (!std::isfinite(x) || x < 0.0) {
      throw InvalidArgument("phasing time prediction: " + field + " has a value " + std::to_string(x) +
                            " (must be finite and >= 0)");
    }
  }
}

void validate(const PredictionProblem& p) {
  if (!(p.step_s > 0.0) || !std::isfinite(p.step_s)) {
    throw InvalidArgument("phasing time prediction: step_s = " + std::to_string(p.step_s) + " must be > 0");
  }
  if (p.horizon_steps < 1) throw InvalidArgument("phasing time prediction: horizon_steps must be >= 1");
  if (p.pairs.empty()) throw InvalidArgument("phasing time prediction: no pairs");
  if (!(p.reference_duty >= 0.0 && p.reference_duty < 1.0)) {
    throw InvalidArgument("phasing time prediction: reference_duty = " + std::to_string(p.reference_duty) +
                          " must be in [0, 1)");
  }
  if (!(p.curve_factor > 0.0 && p.curve_factor <= 1.0)) {
    throw InvalidArgument("phasing time prediction: curve_factor = " + std::to_string(p.curve_factor) +
                          " must be in (0, 1]");
  }
  if (!(p.reference_authority_sigma >= 0.0 && p.reference_authority_sigma < 10.0)) {
    throw InvalidArgument("phasing time prediction: reference_authority_sigma must be in [0, 10)");
  }
  for (const auto& [value, name] : {std::pair{p.authority_factor, "authority_factor"},
                                     std::pair{p.flip_flop_authority_factor, "flip_flop_authority_factor"},
                                     std::pair{p.reassignment_authority_scale, "reassignment_authority_scale"}}) {
    if (!(value > 0.0 && value < 100.0)) {
      throw InvalidArgument(std::string("phasing time prediction: ") + name + " = " + std::to_string(value) +
                            " must be in (0, 100)");
    }
  }
  check_profile(p.reference_authority_rad_s2, "reference_authority_rad_s2");
  for (std::size_t i = 0; i < p.pairs.size(); ++i) {
    const auto& q = p.pairs[i];
    const std::string f = "pairs[" + std::to_string(i) + "] ('" + q.id + "')";
    check_profile(q.authority_rad_s2, f + ".authority_rad_s2");
    if (!std::isfinite(q.theta_rad) || !std::isfinite(q.theta_dot_rad_s) || !std::isfinite(q.target_theta_rad)) {
      throw InvalidArgument("phasing time prediction: " + f + " has a state or target that is not finite");
    }
    if (!(q.p_tt >= 0.0) || !(q.p_vv >= 0.0) || !std::isfinite(q.p_tt) || !std::isfinite(q.p_vv) ||
        !std::isfinite(q.p_tv)) {
      throw InvalidArgument("phasing time prediction: " + f + " has a covariance that is not finite and >= 0");
    }
    if (!(q.authority_sigma >= 0.0 && q.authority_sigma < 10.0)) {
      throw InvalidArgument("phasing time prediction: " + f + ".authority_sigma must be in [0, 10)");
    }
  }
}

/// The pair's two authority profiles (the satellite's and the reference's), built once.
struct PairProfiles {
  allocator::AuthorityProfile satellite;
  allocator::AuthorityProfile reference;
};

/// Mean of a profile over [0, t] (the tabulated mean for t = 0), the last value held beyond the table.
double mean_over(const allocator::AuthorityProfile& a, double t_s) {
  return t_s > 0.0 ? a.velocity_integral(t_s) / t_s : a.mean();
}

/// The law's time [s] from (theta, theta_dot) to (target, 0) with authority factors f_sat, f_ref; +inf when it
/// cannot reach. The flip-flop closed form (Appendix B) with the law's two accelerations from the authorities'
/// means over the manoeuvre: over the horizon first, then over the time found.
struct Law {
  double reference_duty = 0.0;  //!< 0: the flip-flop of the two authorities
  double curve_factor = 1.0;
};

double law_time(const Law& p, const PairProfiles& prof, double theta, double theta_dot, double target, double f_sat,
                double f_ref) {
  const allocator::FlipFlopProblem ff{theta, theta_dot, target, 0.0};
  double t = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    const double a = f_sat * mean_over(prof.satellite, t);
    const double r = f_ref * mean_over(prof.reference, t);
    double fwd = a, bwd = r;
    if (p.reference_duty > 0.0) {
      fwd = p.curve_factor * std::max(0.05 * a, a - p.reference_duty * r);
      bwd = p.curve_factor * p.reference_duty * r;
    }
    if (theta == target && theta_dot == 0.0) return 0.0;
    if (!(fwd > 0.0) || !(bwd > 0.0)) return kInf;
    const allocator::FlipFlopSolution s = allocator::solve_flip_flop_closed_form(ff, fwd, bwd);
    if (s.status == allocator::FlipFlopStatus::kAtTarget) return 0.0;
    if (s.status != allocator::FlipFlopStatus::kSolved || !std::isfinite(s.total_s)) return kInf;
    t = s.total_s;
    if (prof.satellite.is_constant() && prof.reference.is_constant()) break;
  }
  return t;
}

/// The fleet's absolute rates for the empirical-Bayes posterior (the header's "Re-assignment"): member j < pairs is
/// pair j's satellite, member pairs the reference (estimate 0).
struct RatePrior {
  std::vector<double> v;   //!< estimates [rad/s]
  std::vector<double> s2;  //!< their noise variances [rad^2/s^2]
  double mean = 0.0;       //!< their mean
  double spread2 = 0.0;    //!< their sample variance S^2
  double noise2 = 0.0;     //!< the mean noise variance
  [[nodiscard]] double tau_hat() const { return std::sqrt(std::max(0.0, spread2 - noise2)); }
};

RatePrior rate_prior(const std::vector<PredictionPair>& pairs) {
  RatePrior r;
  const std::size_t n = pairs.size() + 1;
  r.v.assign(n, 0.0);
  r.s2.assign(n, 0.0);
  double mean_p = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    r.v[i] = pairs[i].slot_frame_theta_dot_rad_s;
    r.s2[i] = 0.5 * pairs[i].p_vv;
    mean_p += pairs[i].p_vv / static_cast<double>(pairs.size());
  }
  r.s2[n - 1] = 0.5 * mean_p;
  for (std::size_t j = 0; j < n; ++j) {
    r.mean += r.v[j] / static_cast<double>(n);
    r.noise2 += r.s2[j] / static_cast<double>(n);
  }
  for (std::size_t j = 0; j < n; ++j) r.spread2 += (r.v[j] - r.mean) * (r.v[j] - r.mean) / static_cast<double>(n - 1);
  return r;
}

/// One draw of the fleet's absolute rates from the posterior: tau^2 drawn first from its own posterior given the
/// sample variance, (N - 1) S^2 / (tau^2 + mean s^2) ~ chi^2(N - 1) (a fleet of four cannot tell its spread from its
/// noise, and one point estimate of tau would make the interval overconfident either way), then each rate from
/// N(v_j - B_j (v_j - mean), s_j^2 (1 - B_j)) with the mean's own uncertainty (tau^2 + mean s^2) / N common to all.
std::vector<double> draw_rates(const RatePrior& r, Normal& normal) {
  const std::size_t n = r.v.size();
  double chi2 = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double z = normal();
    chi2 += z * z;
  }
  const double tau2 =
      std::max(0.0, static_cast<double>(n - 1) * r.spread2 / std::max(chi2, 1e-12) - r.noise2);
  const double common = std::sqrt((tau2 + r.noise2) / static_cast<double>(n)) * normal();
  std::vector<double> x(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double b = r.s2[j] > 0.0 ? r.s2[j] / (r.s2[j] + tau2) : 0.0;
    x[j] = r.v[j] - b * (r.v[j] - r.mean) + std::sqrt(r.s2[j] * (1.0 - b)) * normal() + b * common;
  }
  return x;
}

/// Per pair: T = kappa L + offset (see the header).
struct Calibration {
  double kappa = 1.0;
  double offset_s = 0.0;
  bool reached = false;    //!< the plan brings the pair in within its horizon
  double nominal_s = 0.0;  //!< the calibrated law at the nominal state and authority
};

std::string days(double s) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(1);
  o << s / 86400.0;
  return o.str();
}

}  // namespace

const char* to_string(PredictionStatus status) {
  switch (status) {
    case PredictionStatus::kConverged: return "converged";
    case PredictionStatus::kBeyondHorizon: return "beyond_horizon";
    case PredictionStatus::kUnreachable: return "unreachable";
  }
  return "unknown";
}

void PredictionOptions::validate() const {
  if (samples < 8 || samples > 100000) {
    throw InvalidArgument("phasing time prediction: samples = " + std::to_string(samples) + " must be in [8, 100000]");
  }
  if (!(common_authority_sigma >= 0.0 && common_authority_sigma < 10.0)) {
    throw InvalidArgument("phasing time prediction: common_authority_sigma = " + std::to_string(common_authority_sigma) +
                          " must be in [0, 10)");
  }
  if (!(min_factor > 0.0 && min_factor <= 1.0)) {
    throw InvalidArgument("phasing time prediction: min_factor = " + std::to_string(min_factor) + " must be in (0, 1]");
  }
  if (!(closed_loop_factor_median > 0.0 && closed_loop_factor_median < 100.0) ||
      !(closed_loop_factor_sigma >= 0.0 && closed_loop_factor_sigma < 10.0)) {
    throw InvalidArgument("phasing time prediction: closed_loop_factor_median must be in (0, 100) and "
                          "closed_loop_factor_sigma in [0, 10)");
  }
  if (!(beyond_horizon_factor_median > 0.0 && beyond_horizon_factor_median < 100.0) ||
      !(beyond_horizon_factor_sigma >= 0.0 && beyond_horizon_factor_sigma < 10.0)) {
    throw InvalidArgument("phasing time prediction: beyond_horizon_factor_median must be in (0, 100) and "
                          "beyond_horizon_factor_sigma in [0, 10)");
  }
  if (!(cap_horizons >= 1.0 && cap_horizons <= 1000.0)) {
    throw InvalidArgument("phasing time prediction: cap_horizons = " + std::to_string(cap_horizons) +
                          " must be in [1, 1000]");
  }
}

double sample_quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw InvalidArgument("sample_quantile: no samples");
  if (!(q >= 0.0 && q <= 1.0)) throw InvalidArgument("sample_quantile: q = " + std::to_string(q) + " not in [0, 1]");
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

PhasingTimePrediction predict_phasing_time(const PredictionProblem& p, const PredictionOptions& o) {
  o.validate();
  validate(p);
  const double horizon_s = static_cast<double>(p.horizon_steps) * p.step_s;
  const double cap_s = o.cap_horizons * horizon_s;
  PhasingTimePrediction out;
  out.cap_s = cap_s;
  out.samples = o.samples;
  out.authority_factor = p.authority_factor;

  const Law law{p.reference_duty, p.curve_factor};
  const Law flip_flop{};  // re-assignment: Planet's flip-flop of the two authorities (the oracle's costs)
  // Calibration on the plan (nominal state, authority factor 1).
  std::vector<Calibration> cal(p.pairs.size());
  std::vector<double> nominal_law(p.pairs.size());
  std::vector<PairProfiles> profiles;
  const allocator::AuthorityProfile reference(p.step_s, p.reference_authority_rad_s2, "reference_authority_rad_s2");
  for (const auto& q : p.pairs) {
    profiles.push_back({allocator::AuthorityProfile(p.step_s, q.authority_rad_s2, "authority_rad_s2"), reference});
  }
  for (std::size_t i = 0; i < p.pairs.size(); ++i) {
    const auto& q = p.pairs[i];
    nominal_law[i] = law_time(law, profiles[i], q.theta_rad, q.theta_dot_rad_s, q.target_theta_rad, p.authority_factor,
                              p.authority_factor);
    cal[i].reached = std::isfinite(q.planned_time_s) && q.planned_time_s >= 0.0 && q.planned_time_s <= horizon_s;
    if (!cal[i].reached || !std::isfinite(nominal_law[i])) continue;
    if (nominal_law[i] >= p.step_s) {
      cal[i].kappa = q.planned_time_s / nominal_law[i];
    } else {
      cal[i].offset_s = q.planned_time_s - nominal_law[i];
    }
  }
  for (std::size_t i = 0; i < p.pairs.size(); ++i) {
    const auto& q = p.pairs[i];
    if (!cal[i].reached) ++out.pairs_beyond_horizon;
    // (a pair the plan does not bring in: the closed loop's factor over Planet's flip-flop, as the re-assignment's)
    const double t = cal[i].reached
                         ? cal[i].kappa * nominal_law[i] + cal[i].offset_s
                         : o.beyond_horizon_factor_median * law_time(flip_flop, profiles[i], q.theta_rad,
                                                                  q.theta_dot_rad_s, q.target_theta_rad,
                                                                  p.flip_flop_authority_factor,
                                                                  p.flip_flop_authority_factor);
    cal[i].nominal_s = std::isfinite(t) ? std::max(0.0, t) : kInf;
    if (!(cal[i].nominal_s <= cap_s)) ++out.pairs_unreachable;
    out.nominal_s = std::max(out.nominal_s, std::min(cal[i].nominal_s, cap_s));
  }

  // Samples.
  Normal normal(p.seed);
  std::vector<double> fleet(static_cast<std::size_t>(o.samples));
  out.reassigned = !p.slots_rad.empty() && p.slots_rad.size() >= p.pairs.size() &&
                   std::any_of(p.pairs.begin(), p.pairs.end(), [](const PredictionPair& q) { return q.free_turn; });
  RatePrior prior;
  if (out.reassigned) {
    prior = rate_prior(p.pairs);
    out.rate_prior_sigma_rad_s = prior.tau_hat();
  }
  allocator::CostMatrix costs{p.pairs.size(), p.slots_rad.size(), {}};
  for (auto& fleet_time : fleet) {
    const double common = 1.0 + o.common_authority_sigma * normal();
    // (the re-assignment keeps its own centre, the model's authority: its factor eta is the closed loop's over it)
    const double f_ref_own = std::max(o.min_factor, common * (1.0 + p.reference_authority_sigma * normal()));
    const double f_ref = p.authority_factor * f_ref_own;
    if (out.reassigned) {
      const std::size_t n = p.pairs.size();
      const double eta = o.closed_loop_factor_median * std::exp(o.closed_loop_factor_sigma * normal());
      const double f_common = common * p.reassignment_authority_scale;
      const std::vector<double> x = draw_rates(prior, normal);
      const double f_ref_model = f_ref_own * p.reassignment_authority_scale;
      costs.values.assign(n * p.slots_rad.size(), kInf);
      for (std::size_t i = 0; i < n; ++i) {
        const auto& q = p.pairs[i];
        const double f_sat = std::max(o.min_factor, f_common * (1.0 + q.authority_sigma * normal()));
        const double theta = q.slot_frame_theta_rad + std::sqrt(q.p_tt) * normal();
        const double rate = x[i] - x[n];
        for (std::size_t j = 0; j < p.slots_rad.size(); ++j) {
          const double slot = p.slots_rad[j];
          const double nearest =
              slot + astro::constants::kTwoPi * std::round((theta - slot) / astro::constants::kTwoPi);
          double best = kInf;
          for (const double turn : {-astro::constants::kTwoPi, 0.0, astro::constants::kTwoPi}) {
            best = std::min(best, law_time(flip_flop, profiles[i], theta, rate, nearest + turn, f_sat, f_ref_model));
          }
          costs.values[i * p.slots_rad.size() + j] = std::min(best, cap_s);
        }
      }
      const allocator::AssignmentSolution a = allocator::solve_lexicographic_bottleneck(costs);
      fleet_time = a.feasible ? std::min(cap_s, eta * a.max_cost()) : cap_s;
      if (!(fleet_time < cap_s)) ++out.capped_samples;
      continue;
    }
    double worst = 0.0;
    bool capped = false;
    // (drawn only when some pair is beyond the horizon: a converged plan's samples stay as they were)
    const double eta = out.pairs_beyond_horizon > 0
                           ? o.beyond_horizon_factor_median * std::exp(o.beyond_horizon_factor_sigma * normal())
                           : o.beyond_horizon_factor_median;
    for (std::size_t i = 0; i < p.pairs.size(); ++i) {
      const auto& q = p.pairs[i];
      const double f_own = std::max(o.min_factor, common * (1.0 + q.authority_sigma * normal()));
      const double f_sat = p.authority_factor * f_own;
      const double z1 = normal(), z2 = normal();
      double theta = q.theta_rad, theta_dot = q.theta_dot_rad_s;
      if (q.p_tt > 0.0) {
        const double l11 = std::sqrt(q.p_tt);
        const double l21 = q.p_tv / l11;
        const double l22 = std::sqrt(std::max(0.0, q.p_vv - l21 * l21));
        theta += l11 * z1;
        theta_dot += l21 * z1 + l22 * z2;
      } else {
        theta_dot += std::sqrt(q.p_vv) * z2;
      }
      // A pair the plan brings in: its calibrated law. One it does not: eta x Planet's flip-flop at the authority
      // the closed loop is expected to get (the header's "Beyond the horizon").
      const Law& pair_law = cal[i].reached ? law : flip_flop;
      const double fs = cal[i].reached ? f_sat : p.flip_flop_authority_factor * f_own;
      const double fr = cal[i].reached ? f_ref : p.flip_flop_authority_factor * f_ref_own;
      double tl = law_time(pair_law, profiles[i], theta, theta_dot, q.target_theta_rad, fs, fr);
      if (q.free_turn) {
        for (const double turn : {-astro::constants::kTwoPi, astro::constants::kTwoPi}) {
          tl = std::min(tl, law_time(pair_law, profiles[i], theta, theta_dot, q.target_theta_rad + turn, fs, fr));
        }
      }
      double t = cal[i].reached ? cal[i].kappa * tl + cal[i].offset_s : eta * tl;
      if (!(t <= cap_s)) {
        t = cap_s;
        capped = true;
      }
      worst = std::max(worst, std::max(0.0, t));
    }
    fleet_time = worst;
    if (capped) ++out.capped_samples;
  }
  std::sort(fleet.begin(), fleet.end());
  out.p10_s = sample_quantile(fleet, 0.1);
  out.p50_s = sample_quantile(fleet, 0.5);
  out.p90_s = sample_quantile(fleet, 0.9);

  std::ostringstream msg;
  if (out.pairs_unreachable > 0) {
    out.status = PredictionStatus::kUnreachable;
    msg << out.pairs_unreachable << " of " << p.pairs.size()
        << " pairs cannot reach their targets with the modelled authority within " << days(cap_s)
        << " days (the cap): the times are capped there";
  } else if (out.pairs_beyond_horizon > 0 || out.p50_s > horizon_s) {
    out.status = PredictionStatus::kBeyondHorizon;
    msg << out.pairs_beyond_horizon << " of " << p.pairs.size() << " pairs not brought in within the "
        << days(horizon_s)
        << "-day horizon; their times are the closed loop's factor over Planet's flip-flop, the last authority held";
  } else {
    out.status = PredictionStatus::kConverged;
    msg << "every pair arrives within the " << days(horizon_s) << "-day horizon";
  }
  if (out.reassigned) {
    msg << "; targets re-solved in every sample (turns not settled; the fleet's rate spread "
        << out.rate_prior_sigma_rad_s * 86400.0 * 180.0 / astro::constants::kPi << " deg/day)";
  }
  msg << "; P10-P50-P90 " << days(out.p10_s) << " / " << days(out.p50_s) << " / " << days(out.p90_s) << " days ("
      << o.samples << " samples";
  if (out.capped_samples > 0) msg << ", " << out.capped_samples << " capped at " << days(cap_s) << " days";
  msg << ")";
  out.message = msg.str();
  return out;
}

}  // namespace dragfleet::controller
