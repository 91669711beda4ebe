#pragma once
// Declarators by name. A scenario vehicle names the declarators it runs
//   "declarators": [{"name": "siz_f", "params": {"epsilon_m": 6, "n_min": 6}}, ...]
// (or, as before, through its siz_t / siz_f keys); the loader checks each
// params object against the type's schema, the agent gets one declarator per
// entry, made afresh for every run, and the scorer gives each its own rows
// under its name (summary.json, table.md, the report).
//
// SIZ_T ("siz_t"), SIZ_F ("siz_f") and the cooperative SIZ_F over the
// swarm's LCDPs, ordered by the flow measured now ("swarm_siz_f",
// vehicles/swarm_siz_f.h) or by the LCDPs' mean flow ("swarm_siz_f_mean_flow",
// vehicles/swarm_siz_f_mean_flow.h), are registered here like any other;
// their parameter schemas are the scenario schema's siz_t / siz_f groups
// without "enabled" (both cooperative ones take siz_f's). A study's
// host adds its own before run_host():
//
//   plume::scenarios::declarator_registry().add({"my_declarator", schema, check, label,
//       [](const nlohmann::json& p) { return std::make_unique<MyDeclarator>(p.at("radius_m").get<double>()); }});

#include "scenarios/named_registry.h"
#include "vehicles/declarator.h"

namespace plume::scenarios {

using DeclaratorType = PartType<vehicles::Declarator>;
using DeclaratorRegistry = NamedRegistry<vehicles::Declarator>;

// The process's registry, holding siz_t, siz_f, swarm_siz_f and
// swarm_siz_f_mean_flow from the first call on.
DeclaratorRegistry& declarator_registry();

}  // namespace plume::scenarios
