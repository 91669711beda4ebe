#pragma once
// Replaceable behavior layers by name (vehicles/replaceable_behaviors.h). A
// scenario vehicle replaces one with
//   "behaviors": {"find_plume": {"name": "zigzag", "params": {...}},
//                 "reacquire_plume": {"name": "cloverleaf", "params": {...}}}
// Without "behaviors" the vehicle flies the built-ins configured by its
// find_plume / reacquire_plume keys, bit for bit as before. The built-ins are
// registered here as "zigzag" and "cloverleaf" (their parameter schemas are
// those keys' groups of the scenario schema); a study's host adds its own
// before run_host(), like declarators (declarator_registry.h).

#include "scenarios/named_registry.h"
#include "vehicles/replaceable_behaviors.h"

namespace plume::scenarios {

using FindPlumeType = PartType<vehicles::FindPlumeBehavior>;
using FindPlumeRegistry = NamedRegistry<vehicles::FindPlumeBehavior>;
using ReacquireType = PartType<vehicles::ReacquireBehavior>;
using ReacquireRegistry = NamedRegistry<vehicles::ReacquireBehavior>;

// The process's registries, holding the built-ins from the first call on.
FindPlumeRegistry& find_plume_registry();
ReacquireRegistry& reacquire_plume_registry();

}  // namespace plume::scenarios
