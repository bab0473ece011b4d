#include "astro/frames/fundamental_arguments.hpp"

#include <cmath>

#include "astro/core/constants.hpp"

namespace dragfleet::astro {

namespace {
constexpr double kArcsecToRad = constants::kPi / (180.0 * 3600.0);
constexpr double kTurnArcsec = 1296000.0;  // [arcsec] one revolution

/// An angle given as c0 [deg] + polynomial in t [arcsec], reduced modulo one turn before conversion.
double luni_solar(double t, double c0_deg, double c1, double c2, double c3, double c4) {
  const double arcsec = c0_deg * 3600.0 + t * (c1 + t * (c2 + t * (c3 + t * c4)));
  return std::fmod(arcsec, kTurnArcsec) * kArcsecToRad;
}
}  // namespace

FundamentalArguments fundamental_arguments_iers2010(double t) {
  FundamentalArguments f{};
  // IERS Conventions 2010 Eq. 5.43 (Simon et al. 1994).
  f[0] = luni_solar(t, 134.96340251, 1717915923.2178, 31.8792, 0.051635, -0.00024470);  // l
  f[1] = luni_solar(t, 357.52910918, 129596581.0481, -0.5532, 0.000136, -0.00001149);   // l'
  f[2] = luni_solar(t, 93.27209062, 1739527262.8478, -12.7512, -0.001037, 0.00000417);  // F
  f[3] = luni_solar(t, 297.85019547, 1602961601.2090, -6.3706, 0.006593, -0.00003169);  // D
  f[4] = luni_solar(t, 125.04455501, -6962890.5431, 7.4722, 0.007702, -0.00005939);     // Omega
  // Eq. 5.44 (Souchay et al. 1999) [rad].
  f[5] = std::fmod(4.402608842 + 2608.7903141574 * t, constants::kTwoPi);   // L_Me
  f[6] = std::fmod(3.176146697 + 1021.3285546211 * t, constants::kTwoPi);   // L_Ve
  f[7] = std::fmod(1.753470314 + 628.3075849991 * t, constants::kTwoPi);    // L_E
  f[8] = std::fmod(6.203480913 + 334.0612426700 * t, constants::kTwoPi);    // L_Ma
  f[9] = std::fmod(0.599546497 + 52.9690962641 * t, constants::kTwoPi);     // L_J
  f[10] = std::fmod(0.874016757 + 21.3299104960 * t, constants::kTwoPi);    // L_Sa
  f[11] = std::fmod(5.481293872 + 7.4781598567 * t, constants::kTwoPi);     // L_U
  f[12] = std::fmod(5.311886287 + 3.8133035638 * t, constants::kTwoPi);     // L_Ne
  f[13] = (0.02438175 + 0.00000538691 * t) * t;                             // p_A
  return f;
}

std::array<double, 5> fundamental_arguments_iau1980(double t) {
  // IERS Conventions 1996 Eq. 5.10 (Vallado 4th ed. Eq. 3-82), arcseconds with the revolution count r = 1296000".
  const auto arg = [t](double c0, double c1, double c2, double c3) {
    const double arcsec = c0 + t * (c1 + t * (c2 + t * c3));
    return std::fmod(arcsec, kTurnArcsec) * kArcsecToRad;
  };
  return {arg(485866.733, 1717915922.633, 31.310, 0.064),   // l  = 134.96298139 deg + (1325 r + 198.8673981 deg) t
          arg(1287099.804, 129596581.224, -0.577, -0.012),  // l'
          arg(335778.877, 1739527263.137, -13.257, 0.011),  // F
          arg(1072261.307, 1602961601.328, -6.891, 0.019),  // D
          arg(450160.280, -6962890.539, 7.455, 0.008)};     // Omega
}

}  // namespace dragfleet::astro
