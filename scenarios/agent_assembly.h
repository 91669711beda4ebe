#pragma once
// One vehicle's agent parts for one run, made from the registries by the
// names and params its scenario gives (declarator_registry.h,
// behavior_registry.h). Called once per vehicle per run, on whichever bus.

#include "scenarios/scenario.h"
#include "vehicles/agent_parts.h"

namespace plume::scenarios {

// Throws std::logic_error if a declarator's name() is not the name it was
// registered under (its declarations would be scored as another's).
vehicles::AgentParts make_agent_parts(const VehicleSpec& vehicle);

// Seals the declarator and behavior registries (named_registry.h): a host
// calls it once its additions are made, before any run.
void seal_registries();

}  // namespace plume::scenarios
