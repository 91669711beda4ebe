#pragma once
// What a VehicleAgent is assembled from beyond its AgentParams: the
// declarators it runs (in this order) and the layers a study replaced. Made
// afresh for every vehicle of every run (scenarios/agent_assembly.h builds
// them from the scenario's names), so no state crosses runs.
#include <memory>
#include <vector>

#include "vehicles/declarator.h"
#include "vehicles/replaceable_behaviors.h"

namespace plume::vehicles {

struct AgentParts {
  std::vector<std::unique_ptr<Declarator>> declarators;
  std::unique_ptr<FindPlumeBehavior> find_plume;       // null: the built-in zig-zag (ZigZagFindPlume)
  std::unique_ptr<ReacquireBehavior> reacquire_plume;  // null: the built-in cloverleaf (CloverleafReacquire)
};

}  // namespace plume::vehicles
