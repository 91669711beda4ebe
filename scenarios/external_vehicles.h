#pragma once
// External vehicles: a scenario vehicle with "external": true is flown by
// another program (any DDS vendor) that joins each run over DDS as its id.
// What a scenario file may say about one, and the buses that cannot carry
// one.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "scenarios/scenario.h"
#include "scenarios/schema_check.h"

namespace plume::scenarios {

// Groups of a vehicle that reach an external vehicle (on
// plume/vehicle_assignment): autopilot (speed_command_max_mps) and
// avoidance (min_separation_m). Every other agent group is the native
// vehicle's own behavior and has no meaning for an external one.
inline constexpr const char* kExternalVehicleGroups[] = {"autopilot", "avoidance"};

// On the scenario document before defaults are filled: an external vehicle
// that sets a group it cannot use, declarator_names on a native vehicle.
std::vector<SchemaProblem> external_vehicle_problems(const nlohmann::json& doc);

// Throws BatchError naming the scenario, each external vehicle and what to
// do, if `scenario` has one: `bus` (e.g. "the in-process bus") cannot carry
// a vehicle that is another program.
void refuse_external_vehicles(const Scenario& scenario, const std::string& bus);

}  // namespace plume::scenarios
