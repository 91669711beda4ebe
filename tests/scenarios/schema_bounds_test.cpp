// scenario.schema.json is the authority on every parameter's bounds; the
// validate() of each configuration struct must say exactly what it says. For
// every bounded number under /world, /instruments and /vehicles/0: a value
// just inside each bound passes both the schema and validate(), a value just
// outside fails both.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>

#include "scenarios/scenario_loader.h"
#include "vehicles/vehicle_config.h"
#include "world/world_config.h"

namespace plume::scenarios {
namespace {

using nlohmann::json;

// Bounds a validate() cannot meet on their own: another field's rule (area
// ordering, speed_command_max_mps <= speed_max_mps) rejects the value just
// inside. Those rules are tested in scenario_loader_test.cpp.
const std::set<std::string> kInsideBlockedByAnotherRule = {
    "/world/area/x_min_m maximum",  "/world/area/x_max_m minimum",
    "/world/area/y_min_m maximum",  "/world/area/y_max_m minimum",
    "/vehicles/0/dynamics/speed_max_mps exclusiveMinimum",
};

struct Section {
  std::string pointer;                             // where the struct sits in a scenario
  json defaults;                                   // json(default-constructed struct)
  std::function<bool(const json&)> cpp_accepts;   // from_json, then validate()
};

template <class Params>
bool validates(const json& j) {
  try {
    validate(j.get<Params>());
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

// The schema's verdict on `value` at `pointer` of an otherwise default scenario.
bool schema_accepts(const std::string& pointer, const json& value) {
  json doc = {{"name", "x"}, {"vehicles", json::array({{{"id", "a"}}})}};
  const JsonSchema& schema = scenario_schema();
  schema.fill_defaults(doc);
  doc[json::json_pointer(pointer)] = value;
  for (const SchemaProblem& p : schema.validate(doc)) {
    if (p.pointer == pointer) return false;
  }
  return true;
}

// Just inside and just outside `bound` (a schema keyword), for a number or an integer.
std::pair<json, json> around(const std::string& keyword, const json& bound, bool integer) {
  const double b = bound.get<double>();
  const bool lower = keyword == "minimum" || keyword == "exclusiveMinimum";
  const bool exclusive = keyword.rfind("exclusive", 0) == 0;
  const double out = lower ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  if (integer) {
    const auto n = bound.get<std::int64_t>();
    const std::int64_t step = lower ? 1 : -1;
    return exclusive ? std::pair<json, json>{n + step, n} : std::pair<json, json>{n, n - step};
  }
  return exclusive ? std::pair<json, json>{std::nextafter(b, -out), b} : std::pair<json, json>{b, std::nextafter(b, out)};
}

int probes = 0;

void probe_leaves(const Section& section, const json& schema_node, const std::string& rel, const json& params) {
  const std::string pointer = section.pointer + rel;
  const json& value = params.at(json::json_pointer(rel));
  if (value.is_object()) {
    for (const auto& [k, v] : value.items()) {
      const json* node = scenario_schema().node_at(pointer + "/" + k);
      ASSERT_NE(node, nullptr) << "schema lacks " << pointer << "/" << k;
      probe_leaves(section, *node, rel + "/" + k, params);
    }
    return;
  }
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      const std::string item = rel + "/" + std::to_string(i);
      // Probe one item with the others at zero, so |vector| rules see only it.
      json zeroed = params;
      for (std::size_t k = 0; k < value.size(); ++k) zeroed[json::json_pointer(rel + "/" + std::to_string(k))] = 0.0;
      probe_leaves(section, schema_node.at("items"), item, zeroed);
    }
    return;
  }
  if (!value.is_number()) return;
  const bool integer = schema_node.value("type", "") == "integer";
  for (const char* keyword : {"minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum"}) {
    if (!schema_node.contains(keyword)) continue;
    const auto [inside, outside] = around(keyword, schema_node.at(keyword), integer);
    const std::string what = pointer + " " + keyword;
    json in = params, out = params;
    in[json::json_pointer(rel)] = inside;
    out[json::json_pointer(rel)] = outside;
    // Schema checked on the whole scenario, so the items of an array are probed as such.
    EXPECT_FALSE(schema_accepts(pointer, outside)) << what << " = " << outside.dump() << " (schema)";
    EXPECT_FALSE(section.cpp_accepts(out)) << what << " = " << outside.dump() << " (validate)";
    if (!kInsideBlockedByAnotherRule.count(what)) {
      EXPECT_TRUE(schema_accepts(pointer, inside)) << what << " = " << inside.dump() << " (schema)";
      EXPECT_TRUE(section.cpp_accepts(in)) << what << " = " << inside.dump() << " (validate)";
    }
    ++probes;
  }
}

void probe(const Section& section) {
  const json& params = section.defaults;
  const json* node = scenario_schema().node_at(section.pointer);
  ASSERT_NE(node, nullptr) << section.pointer;
  probe_leaves(section, *node, "", params);
}

TEST(ScenarioSchema, EveryValidateAgreesWithTheSchemasBounds) {
  probes = 0;
  probe({"/world", json(world::PlumeParams{}), [](const json& j) { return validates<world::PlumeParams>(j); }});
  probe({"/instruments", json(world::InstrumentParams{}),
         [](const json& j) { return validates<world::InstrumentParams>(j); }});
  probe({"/vehicles/0", json(vehicles::AgentParams{}),
         [](const json& j) { return validates<vehicles::AgentParams>(j); }});
  // Every bounded parameter was reached (the count could only fall if the walk broke).
  EXPECT_GE(probes, 100);
}

}  // namespace
}  // namespace plume::scenarios
