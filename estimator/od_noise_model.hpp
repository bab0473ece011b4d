#pragma once
// The error of one OD state by where it came from, as the estimators weigh it (1 sigma; RTN = radial, along-track,
// cross-track of the satellite's orbit).
//
// Defaults (od_noise_defaults):
//   GPS (JSON state vectors)        10 m per axis, 1 cm/s per axis: a single-frequency GPS receiver's navigation
//                                   fix on a CubeSat, the controller's historical default (state_filter);
//   OEM with covariance             the covariance's own sigmas when the ingest gives them, else as OEM without;
//   OEM without covariance          as GPS: an operator's ephemeris is usually a GPS-based OD product;
//   TLE / OMM (SGP4 element sets)   200 m radial, 1 km along-track, 200 m cross-track; 1 m/s per axis (an along-track
//                                   offset of 1 km turns the velocity by n x 1 km); 30 m in semi-major axis.
// The TLE figures follow the public literature on SGP4 element sets near their epoch: of order 1 km, dominated by
// the along-track component, radial and cross-track a few times smaller (EUMETSAT's Metop TLEs: ~600 m RMS, 2 km
// at most over their 7-day validity arc, oiswww.eumetsat.org/metopTLEs; Vallado & Crawford, "SGP4 Orbit
// Determination", AIAA 2008-6770; Osweiler, "Covariance Estimation and Autocorrelation of NORAD Two-Line Element
// Sets", AFIT thesis, 2006). The semi-major axis is what the along-track error GROWTH of a fresh element set
// implies (1-2 km/day at 400-500 km: da = (2/3) a dn / n ~ 7-14 m), taken twice as conservative. A TLE's errors
// are an orbit's (correlated): an along-track offset does not change a, which is why a is given separately
// instead of following from the per-axis sigmas as for an uncorrelated GPS fix.
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace dragfleet::estimator {

enum class OdSource { kGps, kOemCovariance, kOem, kTle };
/// "gps", "oem_covariance", "oem", "tle".
const char* to_string(OdSource source);
std::optional<OdSource> od_source_from_string(std::string_view name);

struct OdNoiseModel {
  double radial_m = 10.0;       //!< 1-sigma position error, radial
  double along_track_m = 10.0;  //!< ... along-track: sets the error of theta
  double cross_track_m = 10.0;  //!< ... cross-track
  double velocity_m_s = 0.01;   //!< 1-sigma velocity error per axis
  /// 1-sigma error of the semi-major axis the state implies; 0 = the per-axis errors taken as independent
  /// (2 sigma_r radial and 2 a^2 v sigma_v / mu along-track, as a GPS fix).
  double semi_major_axis_m = 0.0;
  bool operator==(const OdNoiseModel&) const = default;
  /// InvalidArgument unless every sigma is finite and >= 0 and the position sigmas > 0.
  void validate() const;
};

/// The default model of each source given the GPS one (the fleet's od_position_sigma_m / od_velocity_sigma_m_s).
OdNoiseModel default_od_noise(OdSource source, const OdNoiseModel& gps);

/// 1-sigma of the semi-major axis implied by one state with this noise at semi-major axis a [m].
double semi_major_axis_sigma_m(const OdNoiseModel& noise, double a_m);

/// 1-sigma along-track error [m] of the mean angle (the orbit's centre, what the relative-state fit's line
/// recovers at the state's epoch) implied by one state with this noise at semi-major axis a [m]. An uncorrelated fix
/// (semi_major_axis_m 0): hypot(sigma_T, 2 sigma_v / n) - a radial velocity error v_r leaves the position at the
/// epoch as it is but moves the centre of the relative ellipse by 2 v_r / n along-track (Clohessy-Wiltshire,
/// y(t) = (2 v_r / n)(cos n t - 1)); a fix's along-track velocity and radial position errors move the rate, not the
/// angle at the epoch. At 10 m / 1 cm/s and 500 km the velocity term is 18 m, larger than the position's. An
/// element set (semi_major_axis_m > 0) is one orbit whose velocity follows its position: sigma_T alone.
double mean_angle_sigma_m(const OdNoiseModel& noise, double a_m);

}  // namespace dragfleet::estimator
