#pragma once
// SGP4/SDP4: the analytic propagator of the GP element sets (TLE, OMM), after Vallado, Crawford, Hujsak & Kelso,
// "Revisiting Spacetrack Report #3", AIAA 2006-6753 (the "improved" operation mode of its code by default, the
// AFSPC mode on request; WGS-72 constants by default). Near-earth orbits (period < 225 min) use SGP4 with the
// drag terms of Brouwer-Lane; deep-space orbits add the lunar-solar and resonance terms of SDP4
// (astro/sgp4/sgp4_deep_space.hpp).
//
// Output: position and velocity in TEME (the True Equator, Mean Equinox frame of date the element sets are fitted
// in), converted to SI here. Outcomes that the paper reports as error codes are returned in TemeState::status;
// r and v are NaN unless the status is kOk. The propagator is immutable: propagate() may be called from any thread
// and its result does not depend on earlier calls (the resonance integration restarts from epoch each time).
#include "astro/core/vector_types.hpp"
#include "astro/sgp4/gp_element_set.hpp"
#include "astro/sgp4/sgp4_gravity_model.hpp"
#include "astro/sgp4/sgp4_record.hpp"
#include "astro/sgp4/sgp4_status.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::astro::sgp4 {

struct Sgp4Options {
  GravityModel gravity = GravityModel::kWgs72;
  OpsMode opsmode = OpsMode::kImproved;
  /// Report kEpochElementsSubOrbital (code 5) at every time when the perigee radius at epoch is below one Earth
  /// radius. Off by default, as in the paper's code, which removed this check ("the mrt check in sgp4 handles
  /// decaying satellite cases even if the starting condition is below the surface"): such an element set is
  /// propagated until its radius drops below the surface (kDecayed).
  bool refuse_sub_orbital_epoch = false;
};

/// A state in TEME at an epoch, or the reason there is none.
struct TemeState {
  Sgp4Status status = Sgp4Status::kOk;
  Epoch epoch;              //!< the instant (UTC-based epoch of the element set + tsince)
  double tsince_min = 0.0;  //!< [min] since the element set's epoch
  Vec3 r_teme_m = Vec3::Zero();    //!< [m] TEME of date; NaN unless ok()
  Vec3 v_teme_m_s = Vec3::Zero();  //!< [m/s]; NaN unless ok()

  bool ok() const { return status == Sgp4Status::kOk; }
};

class Sgp4Propagator {
 public:
  /// Initialises SGP4 (the paper's sgp4init). Throws InvalidArgument for non-finite elements; elements SGP4
  /// cannot use (e outside [0, 1), mean motion <= 0) are not an exception: every propagation returns their code.
  explicit Sgp4Propagator(GpElementSet elements, Sgp4Options options = {});

  const GpElementSet& elements() const { return elements_; }
  const Sgp4Options& options() const { return options_; }
  bool deep_space() const { return rec_.deep_space; }
  /// The status of the evaluation at epoch that ends the initialisation (kOk for a usable element set).
  Sgp4Status epoch_status() const { return epoch_status_; }

  /// The state tsince_min minutes after the element set's epoch (negative: before it).
  TemeState propagate_minutes(double tsince_min) const;
  /// The state at an epoch (tsince from the TAI difference of the epochs).
  TemeState propagate(const Epoch& epoch) const;

 private:
  Sgp4Status evaluate(double t_min, Vec3& r_km, Vec3& v_km_s) const;

  GpElementSet elements_;
  Sgp4Options options_;
  detail::Sgp4Record rec_;
  Sgp4Status epoch_status_ = Sgp4Status::kOk;
  bool in_domain_ = false;  //!< 0 <= e < 1 and n > 0: SGP4 can be evaluated at all
};

}  // namespace dragfleet::astro::sgp4
