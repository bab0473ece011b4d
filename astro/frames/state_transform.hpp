#pragma once
// A change of frame of a position-velocity state at one epoch: r' = M r, v' = M v + K r, where M is the rotation
// and K = dM/dt the coupling that a rotating frame adds (K = -M [omega x] for a frame turning at omega). Linear, so
// it also maps 6x6 covariances (jacobian()).
#include "astro/core/vector_types.hpp"

namespace dragfleet::astro {

struct StateTransform {
  Mat3 rotation = Mat3::Identity();        //!< M
  Mat3 velocity_coupling = Mat3::Zero();  //!< K [1/s]

  static StateTransform identity() { return {}; }
  /// A frame rotation without relative angular velocity (precession-nutation, frame bias: their rates, ~1e-11
  /// rad/s, change velocities by < 1e-4 m/s and are neglected as in SOFA and Vallado).
  static StateTransform fixed(const Mat3& m) { return {m, Mat3::Zero()}; }

  Vec3 position(const Vec3& r) const { return rotation * r; }
  Vec3 velocity(const Vec3& r, const Vec3& v) const { return rotation * v + velocity_coupling * r; }
  /// d(r', v')/d(r, v): [[M, 0], [K, M]] (for covariances: C' = J C J^T).
  Mat6 jacobian() const;
  StateTransform inverse() const;
  /// (this o first): apply `first`, then this.
  StateTransform after(const StateTransform& first) const;
};

/// [omega x] as a matrix: skew(w) * r = w x r.
Mat3 skew(const Vec3& w);

}  // namespace dragfleet::astro
