#include "controller/decay_lifetime.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "astro/atmosphere/exponential_atmosphere.hpp"
#include "astro/core/errors.hpp"

namespace dragfleet::controller {

namespace {

constexpr double kKm = 1000.0;
constexpr double kTop = 1000e3;

/// The table's band of altitude h [m] (the last band above its base).
std::size_t band_of(double h) {
  const auto& t = astro::kValladoTable8_4;
  std::size_t j = 0;
  while (j + 1 < t.size() && h >= t[j + 1].base_altitude_km * kKm) ++j;
  return j;
}

double table_density(double h) {
  const auto& b = astro::kValladoTable8_4[band_of(h)];
  return b.nominal_density_kg_m3 * std::exp(-(h - b.base_altitude_km * kKm) / (b.scale_height_km * kKm));
}

/// integral_lo^hi dh / rho(h) over the table, band by band in closed form [m^4 / kg].
double inverse_density_integral(double lo, double hi) {
  const auto& t = astro::kValladoTable8_4;
  double sum = 0.0;
  for (std::size_t j = band_of(lo); j < t.size(); ++j) {
    const double base = t[j].base_altitude_km * kKm;
    const double top = j + 1 < t.size() ? t[j + 1].base_altitude_km * kKm : std::numeric_limits<double>::infinity();
    const double x = std::max(lo, base), y = std::min(hi, top);
    if (y > x) {
      const double H = t[j].scale_height_km * kKm;
      sum += H / t[j].nominal_density_kg_m3 * (std::exp((y - base) / H) - std::exp((x - base) / H));
    }
    if (top >= hi) break;
  }
  return sum;
}

}  // namespace

double decay_rate_at_duty(double da_dt_low_m_s, double da_dt_high_m_s, double duty) {
  if (!std::isfinite(da_dt_low_m_s) || !std::isfinite(da_dt_high_m_s) || !(duty >= -1e-12 && duty <= 1.0 + 1e-12)) {
    throw InvalidArgument("decay_rate_at_duty: rates must be finite and the duty in [0, 1] (duty = " +
                          std::to_string(duty) + ")");
  }
  const double d = std::clamp(duty, 0.0, 1.0);
  return (1.0 - d) * da_dt_low_m_s + d * da_dt_high_m_s;
}

double remaining_lifetime_s(double altitude_m, double decay_rate_m_s, double rate_altitude_m,
                            const LifetimeOptions& options) {
  if (!std::isfinite(altitude_m) || !std::isfinite(rate_altitude_m)) {
    throw InvalidArgument("remaining_lifetime_s: altitude " + std::to_string(altitude_m) + " m or rate altitude " +
                          std::to_string(rate_altitude_m) + " m is not finite");
  }
  if (!std::isfinite(decay_rate_m_s) || decay_rate_m_s > 0.0) {
    throw InvalidArgument("remaining_lifetime_s: decay rate " + std::to_string(decay_rate_m_s) +
                          " m/s must be finite and <= 0");
  }
  const double h_re = options.reentry_altitude_m;
  if (!(h_re > 0.0 && h_re < kTop)) {
    throw InvalidArgument("remaining_lifetime_s: reentry_altitude_m = " + std::to_string(h_re) +
                          " must be in (0, 1000 km)");
  }
  const double h0 = std::clamp(altitude_m, 0.0, kTop);
  if (h0 <= h_re) return 0.0;
  if (decay_rate_m_s == 0.0) return std::numeric_limits<double>::infinity();
  const double rho_k = table_density(std::clamp(rate_altitude_m, 0.0, kTop));
  return rho_k / -decay_rate_m_s * inverse_density_integral(h_re, h0);
}

double altitude_after_m(double altitude_m, double decay_rate_m_s, double rate_altitude_m, double elapsed_s) {
  if (!std::isfinite(elapsed_s) || elapsed_s < 0.0) {
    throw InvalidArgument("altitude_after_m: elapsed time " + std::to_string(elapsed_s) + " s must be finite and >= 0");
  }
  // The same checks as the lifetime (one re-entry altitude below everything: only the rate and altitudes matter).
  (void)remaining_lifetime_s(altitude_m, decay_rate_m_s, rate_altitude_m, LifetimeOptions{1.0});
  const double h0 = std::clamp(altitude_m, 0.0, kTop);
  if (decay_rate_m_s == 0.0 || elapsed_s == 0.0) return h0;
  const double rho_k = table_density(std::clamp(rate_altitude_m, 0.0, kTop));
  // Integral of 1/rho still to descend through [m^4/kg], taken band by band downwards from h0.
  double left = elapsed_s * -decay_rate_m_s / rho_k;
  const auto& t = astro::kValladoTable8_4;
  double h = h0;
  for (std::size_t j = band_of(h0);; --j) {
    const double base = t[j].base_altitude_km * kKm;
    const double H = t[j].scale_height_km * kKm;
    const double rho0 = t[j].nominal_density_kg_m3;
    const double upper = std::exp((h - base) / H);
    const double whole = H / rho0 * (upper - 1.0);  // from h down to the band's base
    if (left <= whole || j == 0) {
      const double x = upper - left * rho0 / H;  // exp((h_end - base) / H)
      return x > 0.0 ? std::max(0.0, base + H * std::log(x)) : 0.0;
    }
    left -= whole;
    h = base;
  }
}

}  // namespace dragfleet::controller
