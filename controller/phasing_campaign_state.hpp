#pragma once
// The phasing campaign's state as JSON (the document dragfleetd stores with each plan): an exact round trip -
// epochs as their whole TAI seconds and fraction, doubles in shortest round-trip form (non-finite ones as the
// strings "nan", "inf", "-inf"), so that a campaign restored from it plans bit for bit as the one that wrote it.
#include <nlohmann/json.hpp>

#include "controller/phasing_campaign.hpp"

namespace dragfleet::controller {

/// Version of the document layout; a document of another version is refused by campaign_state_from_json.
inline constexpr int kCampaignStateVersion = 1;

nlohmann::json campaign_state_to_json(const PhasingCampaignState& state);
/// Throws OptionsError (controller/json_reader.hpp) naming the member for a malformed document.
PhasingCampaignState campaign_state_from_json(const nlohmann::json& doc);

}  // namespace dragfleet::controller
