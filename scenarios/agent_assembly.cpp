#include "scenarios/agent_assembly.h"

#include <stdexcept>

#include "scenarios/behavior_registry.h"
#include "scenarios/declarator_registry.h"

namespace plume::scenarios {

vehicles::AgentParts make_agent_parts(const VehicleSpec& vehicle) {
  vehicles::AgentParts parts;
  for (const NamedPart& d : vehicle.declarators) {
    std::unique_ptr<vehicles::Declarator> made = declarator_registry().make(d.name, d.params);
    if (made->name() != d.name) {
      throw std::logic_error("the declarator registered as \"" + d.name + "\" calls itself \"" +
                             std::string(made->name()) + "\"");
    }
    parts.declarators.push_back(std::move(made));
  }
  if (vehicle.find_plume) parts.find_plume = find_plume_registry().make(vehicle.find_plume->name, vehicle.find_plume->params);
  if (vehicle.reacquire_plume) {
    parts.reacquire_plume = reacquire_plume_registry().make(vehicle.reacquire_plume->name, vehicle.reacquire_plume->params);
  }
  return parts;
}

void seal_registries() {
  declarator_registry().seal();
  find_plume_registry().seal();
  reacquire_plume_registry().seal();
}

}  // namespace plume::scenarios
