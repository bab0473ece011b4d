#pragma once
// The orientation of the Earth in space: the transformations between the celestial frames (GCRF, EME2000, MOD,
// TOD, TEME) and the terrestrial ones (TIRS, ITRF) at an epoch, from a precession-nutation theory and the Earth
// orientation parameters (EOP).
//
//   IERS 2010, CIO based (the default; IERS Conventions 2010 Eq. 5.1): [GCRS] = Q(t) R(t) W(t) [ITRS] with
//     W = R3(-s') R2(x_p) R1(y_p)                          polar motion, s' = -47 uas t (Eq. 5.13)
//     R = R3(-ERA(UT1))                                     Earth rotation angle (Eq. 5.15)
//     Q = [[1-aX^2, -aXY, X], [-aXY, 1-aY^2, Y], [-X, -Y, 1-a(X^2+Y^2)]] R3(s), a = 1/(1+cos d)   (Eq. 5.10)
//         with X, Y of the IAU 2006/2000A series (+ dX, dY from the EOP) and s (astro/frames/cip_series).
//   IAU-76/FK5 (Vallado 4th ed. Sec. 3.7.3, Eq. 3-75): [GCRF] = P N R3(-GAST) W [ITRF], IAU 1976 precession,
//     IAU 1980 nutation with dPsi, dEps, GAST = GMST82 + equation of the equinoxes (astro/frames/iau76_fk5).
//   Velocities: the Earth turns at omega = 7.292115146706979e-5 (1 - LOD/86400) rad/s about the TIRS z axis.
//
// A model is immutable and thread-safe. Each gravity field and atmosphere keeps the model it was built with; the
// edges (dragfleetd from its config, the CLI from --eop) install the process's standard model once at start-up
// (install_standard); until then standard() is the IERS 2010 theory without EOP (zero polar motion and UT1-UTC:
// ~10 m of polar motion and up to 0.9 s of Earth rotation neglected).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "astro/frames/state_transform.hpp"
#include "astro/time/earth_orientation_parameters.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::astro {

enum class EarthOrientationTheory {
  kIers2010Cio,  //!< IAU 2006 precession / IAU 2000A nutation, CIO based (default)
  kIau76Fk5,     //!< IAU 1976 precession / IAU 1980 nutation, equinox based
};

class EarthOrientation {
 public:
  /// EOP from a table (fallback outside its span as chosen), or none (table null: zero EOP with kZero, or
  /// DataUnavailable at every call with kThrow).
  explicit EarthOrientation(std::shared_ptr<const EopTable> table, EopFallback fallback = EopFallback::kZero,
                            EarthOrientationTheory theory = EarthOrientationTheory::kIers2010Cio);
  /// Fixed EOP values at every epoch (an example with published EOP, the CLI's --xp/--ut1-utc options).
  static EarthOrientation with_constant_values(const EarthOrientationValues& values,
                                               EarthOrientationTheory theory = EarthOrientationTheory::kIers2010Cio);

  /// The process's standard model (see the header comment). Never null.
  static std::shared_ptr<const EarthOrientation> standard();
  /// Replaces the standard model for models built afterwards. Call once at start-up, before building models.
  static void install_standard(std::shared_ptr<const EarthOrientation> model);
  /// The IERS 2010 theory with zero EOP (what standard() is until something is installed).
  static std::shared_ptr<const EarthOrientation> without_eop();

  /// EOP at the epoch (table, constant values or zero); throws DataUnavailable outside the table with kThrow.
  EarthOrientationValues values_at(const Epoch& epoch) const;

  /// r_GCRF = M r_ITRF, v_GCRF = M v_ITRF + K r_ITRF.
  StateTransform itrf_to_gcrf(const Epoch& epoch) const;
  /// Position-only rotation r_ITRF = dcm * r_GCRF (the gravity field and the atmosphere: the hot path).
  Mat3 dcm_itrf_gcrf(const Epoch& epoch) const;
  /// r_GCRF = M r_TIRS (pseudo-Earth-fixed: ITRF without polar motion; PEF for the FK5 theory).
  StateTransform tirs_to_gcrf(const Epoch& epoch) const;
  /// TEME of SGP4: r_PEF = R3(GMST82(UT1)) r_TEME (Vallado, Crawford, Hujsak & Kelso 2006, Sec. on TEME),
  /// then PEF -> ITRF by polar motion; to GCRF through ITRF with this model's theory.
  StateTransform teme_to_itrf(const Epoch& epoch) const;
  /// Frames of date of the IAU-76/FK5 reduction (whatever this model's theory): r_GCRF = P r_MOD, r_GCRF = P N r_TOD
  /// (N with this model's dPsi, dEps; zero from a finals2000A table).
  StateTransform mod_to_gcrf(const Epoch& epoch) const;
  StateTransform tod_to_gcrf(const Epoch& epoch) const;
  /// EME2000 (J2000 mean dynamical frame): r_EME2000 = B r_GCRF with the IERS 2010 frame bias (Eq. 5.21):
  /// xi0 = -16.617 mas, eta0 = -6.8192 mas, dalpha0 = -14.6 mas.
  static StateTransform eme2000_to_gcrf();

  /// r_CIRS = dcm * r_GCRF: the celestial intermediate frame of date (TOD for the FK5 theory), inertial to ~1e-11
  /// rad/s, whose z axis is the Earth's rotation pole (the CIP; ITRF's z within the ~0.3" of polar motion). Zonal
  /// theories of the Earth's field (Brouwer mean elements, the energy-integral mean a) are written in it: in GCRF
  /// the pole is ~0.1 deg off z (precession since J2000), a once-per-orbit ~30 m term in mean a at 400 km.
  Mat3 dcm_cirs_gcrf(const Epoch& epoch) const;

  /// Earth rotation rate [rad/s] at the epoch, LOD included.
  double rotation_rate(const Epoch& epoch) const;

  EarthOrientationTheory theory() const { return theory_; }
  EopFallback fallback() const { return fallback_; }
  const EopTable* table() const { return table_.get(); }
  /// "IERS 2010 CIO, EOP <source> (<first> .. <last>)", "..., constant EOP", "..., no EOP".
  std::string description() const;

 private:
  Mat3 polar_motion(const EarthOrientationValues& v, double t_tt) const;  //!< W: r_TIRS = W r_ITRF
  Mat3 celestial_to_intermediate(const Epoch& epoch, const EarthOrientationValues& v) const;  //!< Q (or P N)
  /// Q R3(-ERA), or P N R3(-GAST) for FK5: r_GCRF = this * r_TIRS.
  Mat3 celestial_to_terrestrial_intermediate(const Epoch& epoch, const EarthOrientationValues& v) const;
  StateTransform tirs_to_gcrf(const Epoch& epoch, const EarthOrientationValues& v) const;
  static double rotation_rate_of(const EarthOrientationValues& v);  //!< [rad/s] with the values' LOD

  std::shared_ptr<const EopTable> table_;
  std::optional<EarthOrientationValues> constant_;
  std::uint64_t id_;  //!< unique per model: the per-thread memo of dcm_itrf_gcrf is keyed by it, not by address
  EopFallback fallback_;
  EarthOrientationTheory theory_;
};

}  // namespace dragfleet::astro
