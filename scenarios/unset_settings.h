#pragma once
// Settings a vehicle carries in memory but writes to the canonical scenario
// (scenario_to_json, and so scenario_digest) only when set away from their
// defaults: the swarm's coordination (avoidance.horizon_s,
// avoidance.yield_to_upflow, avoidance.stand_on_distance_m) and the
// cooperation group. Added after results folders existed, so a scenario that
// does not use them keeps the digest it had and its folders still resume.

#include <nlohmann/json.hpp>

namespace plume::scenarios {

// Removes those keys from `vehicle` (one vehicle's canonical JSON) where they
// hold their default value.
void erase_unset_settings(nlohmann::json& vehicle);

}  // namespace plume::scenarios
