#pragma once
// The one JSON mapping of the drag-mode blackout options (controller/blackout.hpp), shared by the phasing codec
// (controller/phasing_options_codec.hpp: top-level keys of a phasing fleet's settings and of a scenario's controller
// block) and the LQR codec (controller/lqr_options_codec.hpp: members of an lqr fleet's "lqr" object and of an LQR
// scenario's controller block). Strict through the caller's reader: a wrong type or a value out of range is an
// OptionsError naming the key's path; unknown keys are refused by the caller's finish().
//
// Keys (units in the names; SI inside):
//   blackout_rules                 ["no_high_drag_in_eclipse" | "no_high_drag_in_sunlight"], each at most once
//   no_high_drag_near_contact_min  [0, 1440]  0 = off; the deployment's ground stations
//   blackout_windows               [{satellite, start, end}] (ISO-8601 UTC, end after start)
//   blackout_span_hours            [1, 168]   rules evaluated over this span from the cycle epoch (48)
//   blackout_sample_step_s         [10, 300]  trajectory sampling for the rules (60)
#include <nlohmann/json.hpp>

#include "controller/blackout.hpp"
#include "controller/json_reader.hpp"

namespace dragfleet::controller {

/// Reads the blackout keys present in `reader` into `options` (absent keys keep the value `options` has; a key
/// given replaces it, so "blackout_rules": [] clears the rules).
void read_blackout_options(JsonObjectReader& reader, BlackoutOptions& options);

/// Every blackout key of `options`: read_blackout_options gives them back (scaled units written as the shortest
/// decimal that reads back to the same SI value, json_reader.hpp's to_settings_unit).
nlohmann::json blackout_options_json(const BlackoutOptions& options);

}  // namespace dragfleet::controller
