#pragma once
// The one mapping between LqrCycleOptions (controller/lqr_cycle.hpp) and JSON: the settings of an lqr fleet in
// dragfleetd (POST/PATCH /api/v1/fleets, refused with 422 when decoding throws), the controller block of an LQR
// scenario file (sim/lqr/lqr_scenario.hpp) and what `dragfleet simulate --against` creates the fleet with. Strict
// (controller/json_reader.hpp): an unknown member, a wrong type or a value out of range is an OptionsError naming
// the member's path ("'lqr.q1' must be a number, got \"x\"").
//
// Fleet settings document (units in the names; every member optional, defaults of LqrCycleOptions):
//   max_od_age_days    (0, 30]        no commands from OD older than this
//   lqr {
//     s1_m2            (0, 100]       the controller's faces S1, S2 (Mazal Sec. II), S2 <= S1
//     s2_m2            [0, 100]
//     cd               (0, 10]        C_D*
//     q1, q2           (0, 1]         q~1, q~2 (normalised units, Sec. III C)
//     rho_chaser_kg_m3, rho_target_kg_m3  (0, 1e-3]  rho_C*, rho_T* (both or neither; neither: NRLMSISE-00 average)
//     a0_km            [6478, 8378]   linearisation reference (absent: the target's mean a at the first cycle)
//     inclination_deg  [0, 180]       plant inclination (absent: the target's at the first cycle)
//     relative_angle   "argument_of_latitude" (Eq. 11) | "relative_mean_longitude"
//     step_s           [1, 86400]     hold of each pitch command
//     horizon_days     (0, 30]        length of one cycle's schedule
//     settle_radius    [0, 10]        the prediction's settling radius (normalised [rad, km] norm)
//     estimate_density true | false   nominal densities from the observed decay since the previous cycle
//     density_estimate_gain (0, 1]    weight of the newest arc in that estimate
//     blackout_rules, no_high_drag_near_contact_min, blackout_windows, blackout_span_hours, blackout_sample_step_s
//                                     drag-mode blackouts, read by the phasing codec's reader
//                                     (controller/blackout_options_codec.hpp): inside one the satellite's pitch is
//                                     fixed at its minimum-drag attitude (controller/lqr_cycle.hpp); windows name
//                                     the fleet's satellites (the simulator's: "chaser", "target")
//   }
// Conversions: decode multiplies (km -> m by 1e3, deg -> rad by pi/180, days -> s by 86400) and encode divides by
// the same constants, so encode(decode(encode(x))) == encode(x) bit for bit, and the options decoded from an
// encoding are a fixed point: decode(encode(decode(encode(x)))) == decode(encode(x)).
#include <string_view>

#include <nlohmann/json.hpp>

#include "controller/json_reader.hpp"
#include "controller/lqr_cycle.hpp"

namespace dragfleet::controller {

/// A fleet's settings document -> options. Throws OptionsError naming the member's path.
LqrCycleOptions decode_lqr_options(const nlohmann::json& settings, std::string_view source = "");

/// Options -> the fleet settings document (every member written, absent optionals omitted).
nlohmann::json encode_lqr_options(const LqrCycleOptions& options);

/// The members of the "lqr" object read through a caller's reader into `options` (members absent keep the value
/// `options` has): the scenario's controller block reads its own members with the same reader before finish().
/// Throws OptionsError naming the member.
void read_lqr_controller_members(JsonObjectReader& reader, LqrCycleOptions& options);

/// The "lqr" object of encode_lqr_options.
nlohmann::json encode_lqr_controller_members(const LqrCycleOptions& options);

}  // namespace dragfleet::controller
