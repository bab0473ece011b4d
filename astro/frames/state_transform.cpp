#include "astro/frames/state_transform.hpp"

namespace dragfleet::astro {

Mat6 StateTransform::jacobian() const {
  Mat6 j = Mat6::Zero();
  j.topLeftCorner<3, 3>() = rotation;
  j.bottomLeftCorner<3, 3>() = velocity_coupling;
  j.bottomRightCorner<3, 3>() = rotation;
  return j;
}

StateTransform StateTransform::inverse() const {
  // r = M^T r', v = M^T (v' - K M^T r')  =>  K_inv = -M^T K M^T.
  const Mat3 mt = rotation.transpose();
  return {mt, -mt * velocity_coupling * mt};
}

StateTransform StateTransform::after(const StateTransform& first) const {
  // r'' = M2 M1 r, v'' = M2 (M1 v + K1 r) + K2 M1 r.
  return {rotation * first.rotation, rotation * first.velocity_coupling + velocity_coupling * first.rotation};
}

Mat3 skew(const Vec3& w) {
  Mat3 m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

}  // namespace dragfleet::astro
