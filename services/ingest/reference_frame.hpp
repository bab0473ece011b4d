#pragma once
// The reference frames an OD state may arrive in, and their conversion to dragfleet's inertial frame (GCRF) with
// the process's standard Earth orientation (astro::EarthOrientation::standard(): IERS 2010 with the EOP file the
// daemon was configured with). Accepted: GCRF, ICRF, EME2000/J2000 (frame bias applied), MOD, TOD, TEME, TIRS/PEF,
// ITRF and every ITRFyyyy realisation (astro::parse_frame_name).
#include <optional>
#include <string>
#include <string_view>

#include "astro/core/vector_types.hpp"
#include "astro/frames/frame.hpp"
#include "astro/time/epoch.hpp"

namespace dragfleet::ingest {

/// Upper-case CCSDS frame name -> frame; nullopt for frames this service does not accept (RTN, ...).
std::optional<astro::Frame> classify_frame(std::string_view name);
/// The accepted names, for error messages.
std::string accepted_frames();

struct EciState {
  astro::Vec3 r_eci_m;
  astro::Vec3 v_eci_m_s;
};

EciState to_eci(astro::Frame frame, const astro::Epoch& epoch, const astro::Vec3& r_m, const astro::Vec3& v_m_s,
                const astro::EarthOrientation& earth);
/// A 6x6 position-velocity covariance in `frame` rotated to GCRF: C' = J C J^T with J the state transform's
/// Jacobian (astro::StateTransform::jacobian).
astro::Mat6 covariance_to_eci(astro::Frame frame, const astro::Epoch& epoch, const astro::Mat6& covariance,
                              const astro::EarthOrientation& earth);

}  // namespace dragfleet::ingest
