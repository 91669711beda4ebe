#include "scenarios/unset_settings.h"

#include "vehicles/vehicle_config.h"

namespace plume::scenarios {

namespace {

using nlohmann::json;

void erase_if_default(json& group, const json& defaults, const char* key) {
  if (group.contains(key) && group.at(key) == defaults.at(key)) group.erase(key);
}

}  // namespace

void erase_unset_settings(json& vehicle) {
  if (vehicle.contains("avoidance")) {
    static const json defaults = vehicles::AvoidanceParams{};
    json& a = vehicle["avoidance"];
    for (const char* key : {"horizon_s", "yield_to_upflow", "stand_on_distance_m"}) erase_if_default(a, defaults, key);
  }
  if (vehicle.contains("cooperation")) {
    static const json defaults = vehicles::CooperationParams{};
    json& c = vehicle["cooperation"];
    for (const char* key : {"declaration_ends_search", "cloverleaf_away_from_neighbours", "cloverleaf_turns",
                             "turns_after_cooperative_declaration", "turn_zone_m", "turn_station_m",
                             "turn_claim_age_s", "turn_wait_max_s"}) erase_if_default(c, defaults, key);
    if (c.empty()) vehicle.erase("cooperation");
  }
}

}  // namespace plume::scenarios
