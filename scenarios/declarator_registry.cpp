#include "scenarios/declarator_registry.h"

#include <cstdio>

#include "scenarios/scenario_loader.h"
#include "vehicles/siz_f.h"
#include "vehicles/siz_t.h"
#include "vehicles/swarm_siz_f.h"
#include "vehicles/vehicle_config.h"

namespace plume::scenarios {

namespace {

using nlohmann::json;

// The scenario schema's group for a vehicle's `key`, less "enabled" (a
// listed declarator runs): one definition of the bounds for both spellings.
json params_schema_of(const char* key) {
  const json* node = scenario_schema().node_at(std::string("/vehicles/0/") + key);
  json schema = node ? *node : json{{"type", "object"}};
  if (schema.contains("properties")) schema["properties"].erase("enabled");
  return schema;
}

template <class Params>
Params params_from(const json& params) {
  json full = params;
  full["enabled"] = true;
  return full.get<Params>();
}

DeclaratorRegistry with_built_in_declarators() {
  DeclaratorRegistry r("declarator");
  r.add({"siz_t", params_schema_of("siz_t"), nullptr,
         [](const json& p) {
           const auto s = params_from<vehicles::SizTParams>(p);
           char buf[96];
           std::snprintf(buf, sizeof buf, "ε_T = %g m, %d LCDPs", s.epsilon_m, s.lcdp_count);
           return std::string(buf);
         },
         [](const json& p) { return std::make_unique<vehicles::SizT>(params_from<vehicles::SizTParams>(p)); }});
  r.add({"siz_f", params_schema_of("siz_f"), nullptr,
         [](const json& p) {
           const auto s = params_from<vehicles::SizFParams>(p);
           char buf[96];
           std::snprintf(buf, sizeof buf, "ε_F = %g m, N_min = %d", s.epsilon_m, s.n_min);
           return std::string(buf);
         },
         [](const json& p) { return std::make_unique<vehicles::SizF>(params_from<vehicles::SizFParams>(p)); }});
  // The cooperative SIZ_F: the same parameters and bounds as siz_f, over the swarm's LCDPs.
  r.add({"swarm_siz_f", params_schema_of("siz_f"), nullptr,
         [](const json& p) {
           const auto s = params_from<vehicles::SizFParams>(p);
           char buf[96];
           std::snprintf(buf, sizeof buf, "over the swarm's LCDPs, ε_F = %g m, N_min = %d", s.epsilon_m, s.n_min);
           return std::string(buf);
         },
         [](const json& p) { return std::make_unique<vehicles::SwarmSizF>(params_from<vehicles::SizFParams>(p)); }});
  return r;
}

}  // namespace

DeclaratorRegistry& declarator_registry() {
  static DeclaratorRegistry registry = with_built_in_declarators();
  return registry;
}

}  // namespace plume::scenarios
