#include "estimator/control_authority.hpp"

#include <cmath>

#include "astro/core/constants.hpp"
#include "astro/core/errors.hpp"
#include "astro/core/parallel_for.hpp"
#include "astro/elements/brouwer_lyddane.hpp"
#include "astro/elements/nonsingular_conversion.hpp"
#include "astro/frames/frames.hpp"
#include "astro/relative/j2_secular_rates.hpp"

namespace dragfleet::estimator {

void ControlAuthorityOptions::validate() const {
  if (!(step_s > 0.0) || !std::isfinite(step_s)) throw InvalidArgument("control authority: step_s must be > 0");
  if (steps < 1) throw InvalidArgument("control authority: steps must be >= 1");
  if (samples_per_orbit < 4) throw InvalidArgument("control authority: samples_per_orbit must be >= 4");
  if (!(floor_altitude_m > 0.0 && floor_altitude_m < 1000e3)) {
    throw InvalidArgument("control authority: floor_altitude_m must be in (0, 1000 km)");
  }
}

namespace {

struct SecularRates {
  double raan, argp, mean_anomaly;  // [rad/s]
};

SecularRates secular_rates(const astro::MeanKeplerian& m) {
  const astro::MeanNonsingular ns = astro::keplerian_to_nonsingular(m);
  const astro::Vec6 f = astro::j2_secular_rates(ns);
  const double e2 = ns.q1 * ns.q1 + ns.q2 * ns.q2;
  // q1 = e cos w, q2 = e sin w rotate at omega_dot: omega_dot = (q1 q2_dot - q2 q1_dot) / e^2.
  const double argp_rate = e2 > 1e-18 ? (ns.q1 * f(4) - ns.q2 * f(3)) / e2 : 0.0;
  return {f(5), argp_rate, f(1) - argp_rate};
}

}  // namespace

ControlAuthorityProfile compute_control_authority(const astro::MeanKeplerian& reference_mean,
                                                  double reference_bc_low_kg_m2, const astro::Atmosphere& atmosphere,
                                                  const std::vector<SatelliteBallistics>& satellites,
                                                  const ControlAuthorityOptions& options) {
  options.validate();
  if (!(reference_bc_low_kg_m2 > 0.0)) throw InvalidArgument("control authority: reference BC_L must be > 0");
  for (const auto& s : satellites) {
    if (!(s.bc_low_kg_m2 > 0.0) || !(s.bc_high_kg_m2 > 0.0) || !std::isfinite(s.bc_low_kg_m2) ||
        !std::isfinite(s.bc_high_kg_m2)) {
      throw InvalidArgument("control authority: satellite '" + s.id + "' needs positive BC_L and BC_H");
    }
    if (!(s.bc_high_kg_m2 < s.bc_low_kg_m2)) {
      throw InvalidArgument("control authority: satellite '" + s.id + "' has BC_H >= BC_L (no authority)");
    }
  }
  const double mu = reference_mean.mu_m3_s2;
  ControlAuthorityProfile out;
  out.epoch = reference_mean.epoch;
  out.reference_mean = reference_mean;
  out.step_s = options.step_s;
  out.reference_mean_a_m = reference_mean.a_m;
  for (const auto& s : satellites) out.ids.push_back(s.id);
  out.theta_ddot_rad_s2.assign(satellites.size(), std::vector<double>(static_cast<std::size_t>(options.steps), 0.0));

  struct OrbitSample {
    double q = 0.0;     // [Pa] 1/2 rho v_rel^2
    double dadt = 0.0;  // [m/s] Gauss's da/dt of the reference in low drag
  };
  std::vector<OrbitSample> samples(static_cast<std::size_t>(options.samples_per_orbit));
  astro::MeanKeplerian m = reference_mean;
  for (int k = 0; k < options.steps; ++k) {
    const astro::Epoch t_k = reference_mean.epoch + k * options.step_s;
    const SecularRates rates = secular_rates(m);
    const double period = astro::constants::kTwoPi / std::sqrt(mu / (m.a_m * m.a_m * m.a_m));
    // The samples of one orbit on two threads (astro/core/parallel_for.hpp), summed in sample order afterwards so
    // that the profile does not depend on the interleaving.
    astro::parallel_for(samples.size(), [&](std::size_t j) {
      const double dt = period * static_cast<double>(j) / options.samples_per_orbit;
      astro::MeanKeplerian mj = m;
      mj.epoch = t_k + dt;
      mj.raan_rad += rates.raan * dt;
      mj.argp_rad += rates.argp * dt;
      mj.M_rad += rates.mean_anomaly * dt;
      const astro::CartesianState s = astro::mean_to_cartesian(mj);
      const astro::Vec3 v_rel = astro::velocity_relative_to_atmosphere_eci(s.r_eci_m, s.v_eci_m_s);
      const double rho = atmosphere.density(s.epoch, s.r_eci_m);
      samples[j].q = 0.5 * rho * v_rel.squaredNorm();
      // Gauss: da/dt = -(a^2/mu) rho |v_rel| (v . v_rel) / BC for the reference in low drag.
      samples[j].dadt = -(m.a_m * m.a_m / mu) * rho * v_rel.norm() * s.v_eci_m_s.dot(v_rel) / reference_bc_low_kg_m2;
    });
    double q_sum = 0.0, dadt_sum = 0.0;
    for (const OrbitSample& x : samples) {
      q_sum += x.q;
      dadt_sum += x.dadt;
    }
    const double q = q_sum / options.samples_per_orbit;
    out.q_ref_pa.push_back(q);
    out.reference_a_m.push_back(m.a_m);
    for (std::size_t i = 0; i < satellites.size(); ++i) {
      out.theta_ddot_rad_s2[i][static_cast<std::size_t>(k)] =
          3.0 * q / reference_mean.a_m * (1.0 / satellites[i].bc_high_kg_m2 - 1.0 / satellites[i].bc_low_kg_m2);
    }
    // Advance the mean elements one step (secular drift, decay of a; Euler on the slowly varying decay rate).
    m.epoch = t_k + options.step_s;
    m.raan_rad += rates.raan * options.step_s;
    m.argp_rad += rates.argp * options.step_s;
    m.M_rad = std::fmod(m.M_rad + rates.mean_anomaly * options.step_s, astro::constants::kTwoPi);
    // Re-entry within the horizon (issue 21, "decay is an outcome"): from the step whose start would lie below the
    // floor, a is held at its last value above it - the planner keeps planning on the fleet's last authority, and
    // the lifetime model warns of the re-entry - rather than the whole cycle failing.
    const double a_next = m.a_m + dadt_sum / options.samples_per_orbit * options.step_s;
    if (a_next > astro::constants::kEarthRadius + options.floor_altitude_m) {
      m.a_m = a_next;
    } else if (out.reentry_step < 0) {
      out.reentry_step = k + 1;
    }
  }
  return out;
}

}  // namespace dragfleet::estimator
