#include "scenarios/declarator_registry.h"

#include <cstdio>

#include "scenarios/scenario_loader.h"
#include "vehicles/siz_f.h"
#include "vehicles/siz_t.h"
#include "vehicles/swarm_siz_f.h"
#include "vehicles/swarm_siz_f_confirmed.h"
#include "vehicles/swarm_siz_f_mean_flow.h"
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

json swarm_siz_f_schema() {
  json schema = params_schema_of("siz_f");
  schema["properties"]["min_vehicles"] = {
      {"title", "Vehicles in the zone"},
      {"description", "Declares only if the LCDPs in the zone were recorded by at least this many vehicles (1: any)."},
      {"type", "integer"},
      {"minimum", 1},
      {"maximum", vehicles::SwarmSizF::kMaxVehicles},
      {"default", 1}};
  schema["properties"]["after_front"] = {
      {"title", "LCDPs after the front"},
      {"description", "Declares only if at least this many of the zone's LCDPs arrived after its centre p1, the most up-flow LCDP (0: any): the swarm came back to the front and did not pass it."},
      {"type", "integer"},
      {"minimum", 0},
      {"maximum", 1000},
      {"default", 0}};
  return schema;
}

vehicles::SwarmSizFParams swarm_siz_f_params(const json& p) {
  vehicles::SwarmSizFParams s;
  s.epsilon_m = p.at("epsilon_m").get<double>();
  s.n_min = p.at("n_min").get<int>();
  s.min_vehicles = p.at("min_vehicles").get<int>();
  s.after_front = p.at("after_front").get<int>();
  return s;
}

vehicles::SwarmSizFMeanFlowParams swarm_siz_f_mean_flow_params(const json& p) {
  const auto f = params_from<vehicles::SizFParams>(p);
  return {f.epsilon_m, f.n_min};
}

json swarm_siz_f_confirmed_schema() {
  json schema = params_schema_of("siz_f");
  schema["properties"]["epsilon_m"]["default"] = 7.0;
  schema["properties"]["n_min"]["default"] = 4;
  schema["properties"]["confirm_s"] = {
      {"title", "Confirmation time, s"},
      {"description", "Declares only if the zone already holds over the LCDPs last detected at least this long ago (or the core confirms it)."},
      {"type", "number"},
      {"minimum", 0.0},
      {"maximum", 1000.0},
      {"default", 60.0}};
  schema["properties"]["core_m"] = {
      {"title", "Core radius, m"},
      {"description", "Radius about p1 of the core that confirms the zone at once."},
      {"type", "number"},
      {"exclusiveMinimum", 0.0},
      {"maximum", 100.0},
      {"default", 1.0}};
  schema["properties"]["core_n"] = {
      {"title", "LCDPs in the core"},
      {"description", "LCDPs (p1 included) within core_m of p1 that confirm the zone at once (0: only the time confirms)."},
      {"type", "integer"},
      {"minimum", 0},
      {"maximum", 1000},
      {"default", 3}};
  return schema;
}

vehicles::SwarmSizFConfirmedParams swarm_siz_f_confirmed_params(const json& p) {
  vehicles::SwarmSizFConfirmedParams s;
  s.epsilon_m = p.at("epsilon_m").get<double>();
  s.n_min = p.at("n_min").get<int>();
  s.confirm_s = p.at("confirm_s").get<double>();
  s.core_m = p.at("core_m").get<double>();
  s.core_n = p.at("core_n").get<int>();
  return s;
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
  // The cooperative SIZ_F: siz_f's parameters and bounds, and the vehicles the zone must hold.
  r.add({"swarm_siz_f", swarm_siz_f_schema(), nullptr,
         [](const json& p) {
           const auto s = swarm_siz_f_params(p);
           char buf[128];
           std::snprintf(buf, sizeof buf, "over the swarm's LCDPs, ε_F = %g m, N_min = %d", s.epsilon_m, s.n_min);
           std::string label = buf;
           if (s.min_vehicles > 1) label += ", from " + std::to_string(s.min_vehicles) + " vehicles";
           if (s.after_front > 0) label += ", " + std::to_string(s.after_front) + " after the front";
           return label;
         },
         [](const json& p) { return std::make_unique<vehicles::SwarmSizF>(swarm_siz_f_params(p)); }});
  // The cooperative SIZ_F ordered by the LCDPs' mean flow: siz_f's parameters and bounds.
  r.add({"swarm_siz_f_mean_flow", params_schema_of("siz_f"), nullptr,
         [](const json& p) {
           const auto s = swarm_siz_f_mean_flow_params(p);
           char buf[128];
           std::snprintf(buf, sizeof buf, "over the swarm's LCDPs along their mean flow, ε_F = %g m, N_min = %d",
                         s.epsilon_m, s.n_min);
           return std::string(buf);
         },
         [](const json& p) {
           return std::make_unique<vehicles::SwarmSizFMeanFlow>(swarm_siz_f_mean_flow_params(p));
         }});
  // The same with the zone confirmed by time or by a core about p1.
  r.add({"swarm_siz_f_confirmed", swarm_siz_f_confirmed_schema(), nullptr,
         [](const json& p) {
           const auto s = swarm_siz_f_confirmed_params(p);
           char buf[192];
           std::snprintf(buf, sizeof buf,
                         "over the swarm's LCDPs along their mean flow, ε_F = %g m, N_min = %d, confirmed after %g s "
                         "or by %d LCDPs within %g m",
                         s.epsilon_m, s.n_min, s.confirm_s, s.core_n, s.core_m);
           return std::string(buf);
         },
         [](const json& p) {
           return std::make_unique<vehicles::SwarmSizFConfirmed>(swarm_siz_f_confirmed_params(p));
         }});
  return r;
}

}  // namespace

DeclaratorRegistry& declarator_registry() {
  static DeclaratorRegistry registry = with_built_in_declarators();
  return registry;
}

}  // namespace plume::scenarios
