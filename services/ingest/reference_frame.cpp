#include "services/ingest/reference_frame.hpp"

namespace dragfleet::ingest {

std::optional<astro::Frame> classify_frame(std::string_view name) { return astro::parse_frame_name(name); }

std::string accepted_frames() { return "GCRF, ICRF, EME2000, J2000, MOD, TOD, TEME, TIRS, PEF, ITRF, ITRFyyyy"; }

EciState to_eci(astro::Frame frame, const astro::Epoch& epoch, const astro::Vec3& r_m, const astro::Vec3& v_m_s,
                const astro::EarthOrientation& earth) {
  if (frame == astro::Frame::kGcrf) return {r_m, v_m_s};
  const astro::StateTransform t = astro::frame_transform(frame, astro::Frame::kGcrf, epoch, earth);
  return {t.position(r_m), t.velocity(r_m, v_m_s)};
}

astro::Mat6 covariance_to_eci(astro::Frame frame, const astro::Epoch& epoch, const astro::Mat6& covariance,
                              const astro::EarthOrientation& earth) {
  if (frame == astro::Frame::kGcrf) return covariance;
  const astro::Mat6 j = astro::frame_transform(frame, astro::Frame::kGcrf, epoch, earth).jacobian();
  return j * covariance * j.transpose();
}

}  // namespace dragfleet::ingest
