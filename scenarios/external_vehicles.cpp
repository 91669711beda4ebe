#include "scenarios/external_vehicles.h"

#include <algorithm>
#include <iterator>

#include "scenarios/batch_error.h"

namespace plume::scenarios {

using nlohmann::json;

namespace {
// Keys of a vehicle that are not agent groups (the schema's vehicle items).
constexpr const char* kIdentityKeys[] = {"id", "home_m", "depth_m", "external", "declarator_names"};

bool listed(const std::string& key, const char* const* first, const char* const* last) {
  return std::find_if(first, last, [&](const char* k) { return key == k; }) != last;
}
}  // namespace

std::vector<SchemaProblem> external_vehicle_problems(const json& doc) {
  std::vector<SchemaProblem> problems;
  if (!doc.contains("vehicles") || !doc["vehicles"].is_array()) return problems;
  const json& vehicles = doc["vehicles"];
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const json& v = vehicles[i];
    if (!v.is_object()) continue;
    const std::string base = "/vehicles/" + std::to_string(i);
    const bool external = v.contains("external") && v["external"].is_boolean() && v["external"].get<bool>();
    if (!external) {
      if (v.contains("declarator_names")) {
        problems.push_back({base + "/declarator_names",
                            "expected declarator_names only on an external vehicle (\"external\": true); a native "
                            "vehicle's declarators are siz_t and siz_f"});
      }
      continue;
    }
    if (!v.contains("declarator_names")) {
      problems.push_back({base, "expected declarator_names on an external vehicle (the names its SourceDeclarations "
                                "carry, which the scorer scores), found none"});
    }
    for (const auto& [key, value] : v.items()) {
      if (listed(key, std::begin(kIdentityKeys), std::end(kIdentityKeys)) ||
          listed(key, std::begin(kExternalVehicleGroups), std::end(kExternalVehicleGroups))) {
        continue;
      }
      problems.push_back({base + "/" + key,
                          "expected no " + key + " on an external vehicle: it flies its own behaviors (an external "
                          "vehicle may set id, home_m, depth_m, declarator_names, autopilot and avoidance)"});
    }
  }
  return problems;
}

void refuse_external_vehicles(const Scenario& scenario, const std::string& bus) {
  std::string listed_ids;
  for (std::size_t i = 0; i < scenario.vehicles.size(); ++i) {
    if (!scenario.vehicles[i].external) continue;
    listed_ids += (listed_ids.empty() ? "" : ", ") + std::string("/vehicles/") + std::to_string(i) + " (" +
                  scenario.vehicles[i].id + ")";
  }
  if (listed_ids.empty()) return;
  throw BatchError("scenario " + scenario.name + ": " + listed_ids + " is external (\"external\": true, flown by " +
                   "another program over DDS); " + bus + " cannot carry it: run with --bus dds");
}

}  // namespace plume::scenarios
