#pragma once
// A satellite's remaining orbital lifetime at its planned duty (issue 21, "decay is an outcome"). Pure.
//
// Model. The controller knows each satellite's mean decay rate over its horizon in low and in high drag
// (controller::PhasingController::decay_rates, command_gen::DecayRates: the reference's mean decay in low drag on
// the controller's own propagation of the authority model, scaled by the satellites' BCs); at its planned mean duty
// d the rate is da/dt = (1 - d) da/dt_low + d da/dt_high. For a circular orbit da/dt = -rho(h) sqrt(mu a) / BC
// (Vallado, Fundamentals of Astrodynamics, 4th ed., Eq. 9-40 with e = 0), so with the ballistic coefficient and the
// duty held
//   dh/dt = k rho(h) / rho(h_k),        k = da/dt at the altitude h_k where the rate was measured (< 0),
// neglecting the sqrt(a) factor (2 % from 500 to 200 km). The density's shape in altitude is Vallado's Table 8-4
// (astro/atmosphere/exponential_atmosphere.hpp, piecewise exponential, band j: rho = rho0_j exp(-(h - b_j) / H_j));
// its level is the controller's, through k. Then the time from h0 down to the re-entry altitude h_re is
//   t = rho(h_k) / |k| * integral_{h_re}^{h0} dh / rho(h),
// and in band j the integral is closed: (H_j / rho0_j) [exp((h - b_j) / H_j)] between the band's limits. Within one
// band and with h_k = h0 this is t = H / |k| (1 - exp(-(h0 - h_re) / H)).
// Stated limits: the density level is the controller's over its horizon, held for the whole descent (no solar cycle
// beyond it); the duty is held; altitudes are mean semi-major axis minus the equatorial radius, clamped to the
// table's [0, 1000 km].
namespace dragfleet::controller {

struct LifetimeOptions {
  double reentry_altitude_m = 200e3;  //!< h_re: where the lifetime ends (> 0, < 1000 km)
};

/// The remaining lifetime [s] from altitude altitude_m down to options.reentry_altitude_m for a decay rate
/// decay_rate_m_s (da/dt, <= 0) measured at rate_altitude_m. +inf for a rate of 0; 0 at or below the re-entry
/// altitude. InvalidArgument for a positive or non-finite rate or a non-finite altitude.
double remaining_lifetime_s(double altitude_m, double decay_rate_m_s, double rate_altitude_m,
                            const LifetimeOptions& options = {});

/// The altitude [m] reached after `elapsed_s` of decay from altitude_m, the inverse of remaining_lifetime_s: the h
/// at which rho(h_k) / |k| integral_h^{h0} dh' / rho(h') = elapsed_s, solved band by band in closed form (in band j,
/// integral_h^{y} = (H_j / rho0_j) (exp((y - b_j) / H_j) - exp((h - b_j) / H_j))). Within one band this is
/// h = h0 + H ln(1 - |k| t / H). Floors at 0 (the table's bottom); altitude_m itself for a rate of 0.
/// InvalidArgument as remaining_lifetime_s, and for a negative or non-finite elapsed time.
double altitude_after_m(double altitude_m, double decay_rate_m_s, double rate_altitude_m, double elapsed_s);

/// da/dt at mean duty `duty` in [0, 1] from the low- and high-drag rates [m/s].
double decay_rate_at_duty(double da_dt_low_m_s, double da_dt_high_m_s, double duty);

}  // namespace dragfleet::controller
