#include "scenarios/behavior_registry.h"

#include "scenarios/scenario_loader.h"
#include "vehicles/find_plume.h"
#include "vehicles/reacquire_plume.h"
#include "vehicles/vehicle_config.h"

namespace plume::scenarios {

namespace {

using nlohmann::json;

json params_schema_of(const char* key) {
  const json* node = scenario_schema().node_at(std::string("/vehicles/0/") + key);
  return node ? *node : json{{"type", "object"}};
}

}  // namespace

FindPlumeRegistry& find_plume_registry() {
  static FindPlumeRegistry registry = [] {
    FindPlumeRegistry r("Find-Plume behavior");
    r.add({"zigzag", params_schema_of("find_plume"), nullptr, nullptr, [](const json& p) {
             return std::make_unique<vehicles::ZigZagFindPlume>(p.get<vehicles::FindPlumeParams>());
           }});
    return r;
  }();
  return registry;
}

ReacquireRegistry& reacquire_plume_registry() {
  static ReacquireRegistry registry = [] {
    ReacquireRegistry r("Reacquire-Plume behavior");
    r.add({"cloverleaf", params_schema_of("reacquire_plume"), nullptr, nullptr, [](const json& p) {
             return std::make_unique<vehicles::CloverleafReacquire>(p.get<vehicles::ReacquirePlumeParams>());
           }});
    return r;
  }();
  return registry;
}

}  // namespace plume::scenarios
