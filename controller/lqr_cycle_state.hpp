#pragma once
// LqrCycleState <-> JSON, exactly: numbers are written with the shortest representation that reads back to the
// same double (nlohmann::json), epochs as their stored TAI parts (whole seconds and fraction, astro::Epoch::
// from_tai_parts) beside a UTC string for people, the document tagged {"kind": "lqr"}. dragfleetd stores it with
// each plan (CycleOutcome::campaign_state, services/daemon/cycle_runner.hpp) and hands it to the next cycle;
// decoding is strict (controller/json_reader.hpp): an unknown or mistyped member is an OptionsError naming its path.
#include <string_view>

#include <nlohmann/json.hpp>

#include "controller/lqr_cycle.hpp"

namespace dragfleet::controller {

inline constexpr const char* kLqrStateKind = "lqr";  //!< the "kind" member of the document

/// True when `json` is an object tagged as an LQR cycle state (another controller's state is not).
bool is_lqr_state(const nlohmann::json& json);

nlohmann::json lqr_state_to_json(const LqrCycleState& state);

/// `path`: where the object sits in its document ("campaign_state"), for messages; `source` prefixes them.
LqrCycleState lqr_state_from_json(const nlohmann::json& json, std::string_view path = "", std::string_view source = "");

}  // namespace dragfleet::controller
