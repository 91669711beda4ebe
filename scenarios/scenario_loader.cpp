#include "scenarios/scenario_loader.h"

#include <algorithm>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "scenarios/behavior_registry.h"
#include "scenarios/declarator_registry.h"
#include "scenarios/embedded_schema.h"
#include "scenarios/external_vehicles.h"
#include "scenarios/json_depth.h"
#include "scenarios/unset_settings.h"
#include "scenarios/work_limits.h"
#include "vehicles/vehicle_agent.h"
#include "vehicles/vehicle_config.h"
#include "world/world_config.h"

namespace plume::scenarios {

namespace {

using nlohmann::json;

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += (s.empty() ? "" : "\n") + l;
  return s;
}

std::string at(const std::string& source, const std::string& pointer, const std::string& message) {
  return source + ": " + (pointer.empty() ? "/" : pointer) + ": " + message;
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 7: msg"
// becomes "source:3:7: invalid JSON: msg".
std::string parse_error_message(const std::string& source, const std::string& text, const json::exception& e) {
  const std::string what = e.what();
  const std::string marker = "parse error at line ";
  const auto p = what.find(marker);
  if (p != std::string::npos) {
    int line = 0, column = 0;
    if (std::sscanf(what.c_str() + p + marker.size(), "%d, column %d", &line, &column) == 2) {
      const auto colon = what.find(": ", p + marker.size());
      const std::string detail = colon == std::string::npos ? what : what.substr(colon + 2);
      return source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": invalid JSON: " + detail;
    }
  }
  // Number overflow (e.g. 1e400 would be infinite): locate the literal.
  const auto q1 = what.find('\'');
  const auto q2 = q1 == std::string::npos ? q1 : what.find('\'', q1 + 1);
  if (q2 != std::string::npos) {
    const std::string literal = what.substr(q1 + 1, q2 - q1 - 1);
    const auto pos = text.find(literal);
    if (pos != std::string::npos) {
      int line = 1, column = 1;
      for (std::size_t i = 0; i < pos; ++i) {
        if (text[i] == '\n') {
          ++line;
          column = 1;
        } else {
          ++column;
        }
      }
      return source + ":" + std::to_string(line) + ":" + std::to_string(column) +
             ": expected a finite number, found " + literal + " (out of range of a double)";
    }
  }
  return source + ": invalid JSON: " + what;
}

bool inside(const world::Area& a, const Eigen::Vector2d& p) { return a.contains(p); }

// A list and the keys it replaces cannot both be given: one would be ignored.
void check_one_spelling(const json& vehicles, std::vector<std::string>& errors, const std::string& source) {
  struct Spelling {
    const char* list_pointer;  // within a vehicle
    std::vector<const char*> keys;
    const char* hint;
  };
  const Spelling spellings[] = {
      {"/declarators", {"siz_t", "siz_f"}, "list siz_t / siz_f in declarators instead"},
      {"/behaviors/find_plume", {"find_plume"}, "give its params in behaviors/find_plume/params"},
      {"/behaviors/reacquire_plume", {"reacquire_plume"}, "give its params in behaviors/reacquire_plume/params"},
  };
  if (!vehicles.is_array()) return;
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const json& v = vehicles[i];
    if (!v.is_object()) continue;
    const std::string base = "/vehicles/" + std::to_string(i);
    for (const Spelling& sp : spellings) {
      if (!v.contains(json::json_pointer(sp.list_pointer))) continue;
      for (const char* key : sp.keys) {
        if (v.contains(key)) {
          errors.push_back(at(source, base + "/" + key,
                              std::string("expected no \"") + key + "\" key beside " + base + sp.list_pointer +
                                  ", found both (" + sp.hint + ")"));
        }
      }
    }
  }
}

// Resolves one named part (name lookup, params checked, defaults filled).
template <class Registry>
std::optional<NamedPart> named_part(const Registry& registry, const json& entry, const std::string& pointer,
                                    const std::string& source, std::vector<std::string>& errors) {
  NamedPart part;
  part.name = entry.at("name").get<std::string>();
  part.params = entry.contains("params") ? entry.at("params") : json::object();
  const std::vector<SchemaProblem> problems = registry.resolve(part.name, part.params);
  for (const SchemaProblem& p : problems) {
    errors.push_back(at(source, p.pointer.empty() && !registry.contains(part.name) ? pointer + "/name"
                                                                                  : pointer + "/params" + p.pointer,
                        p.message));
  }
  if (!problems.empty()) return std::nullopt;
  return part;
}

// The vehicle's declarator list (as listed, or siz_t / siz_f from their keys)
// and its replaced behaviors.
void resolve_parts(const json& v, const std::string& base, const std::string& source, VehicleSpec& spec,
                   std::vector<std::string>& errors) {
  if (v.contains("declarators")) {
    spec.declarators_listed = true;
    spec.agent.siz_t.enabled = false;
    spec.agent.siz_f.enabled = false;
    const json& list = v.at("declarators");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string pointer = base + "/declarators/" + std::to_string(k);
      auto part = named_part(declarator_registry(), list[k], pointer, source, errors);
      if (!part) continue;
      for (const NamedPart& d : spec.declarators) {
        if (d.name == part->name) {
          errors.push_back(at(source, pointer + "/name",
                              "expected each declarator once per vehicle (its rows carry its name), found \"" +
                                  part->name + "\" again"));
        }
      }
      spec.declarators.push_back(std::move(*part));
    }
  } else {
    for (const char* key : {"siz_t", "siz_f"}) {
      json params = v.at(key);
      if (!params.at("enabled").get<bool>()) continue;
      params.erase("enabled");
      spec.declarators.push_back({key, std::move(params)});
    }
  }
  if (v.contains("behaviors")) {
    const json& b = v.at("behaviors");
    if (b.contains("find_plume")) {
      spec.find_plume = named_part(find_plume_registry(), b.at("find_plume"), base + "/behaviors/find_plume", source, errors);
    }
    if (b.contains("reacquire_plume")) {
      spec.reacquire_plume =
          named_part(reacquire_plume_registry(), b.at("reacquire_plume"), base + "/behaviors/reacquire_plume", source, errors);
    }
  }
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> messages)
    : std::runtime_error(join_lines(messages)), messages_(std::move(messages)) {}

const JsonSchema& scenario_schema() {
  static const JsonSchema schema(json::parse(kEmbeddedScenarioSchema));
  return schema;
}

Scenario load_scenario_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const char* why = std::filesystem::exists(path) ? "cannot read the file" : "no such file";
    throw ScenarioError({path.string() + ": " + why});
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_scenario(buffer.str(), path.string());
}

Scenario parse_scenario(const std::string& text, const std::string& source) {
  const JsonDepth depth = json_nesting_depth(text);
  if (depth.over_limit) {
    throw ScenarioError({source + ": byte " + std::to_string(depth.offset + 1) + ": expected JSON nested at most " +
                         std::to_string(kMaxScenarioNestingDepth) + " levels deep, found deeper (a scenario is 5)"});
  }
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw ScenarioError({parse_error_message(source, text, e)});
  }
  return scenario_from_json(std::move(doc), source);
}

Scenario scenario_from_json(json doc, const std::string& source) {
  const JsonSchema& schema = scenario_schema();
  std::vector<std::string> errors;
  auto report = [&](const std::vector<SchemaProblem>& problems) {
    for (const auto& p : problems) errors.push_back(at(source, p.pointer, p.message));
  };
  if (!doc.is_object()) {
    throw ScenarioError({at(source, "", "expected an object (a scenario), found " + found_text(doc))});
  }
  report(non_finite_numbers(doc));
  report(schema.unknown_keys(doc));
  if (doc.contains("vehicles")) check_one_spelling(doc.at("vehicles"), errors, source);
  if (!errors.empty()) throw ScenarioError(errors);
  report(external_vehicle_problems(doc));  // before defaults fill the groups an external vehicle may not set
  if (!errors.empty()) throw ScenarioError(errors);
  schema.fill_defaults(doc);
  report(schema.validate(doc));
  if (!errors.empty()) throw ScenarioError(errors);

  Scenario s;
  std::string where = "";
  try {
    s.name = doc.at("name").get<std::string>();
    s.description = doc.at("description").get<std::string>();
    where = "/world";
    doc.at("world").get_to(s.world);
    where = "/instruments";
    doc.at("instruments").get_to(s.instruments);
    const json& vehicles = doc.at("vehicles");
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      where = "/vehicles/" + std::to_string(i);
      json v = vehicles[i];
      VehicleSpec spec;
      spec.id = v.at("id").get<std::string>();
      v.at("home_m").get_to(spec.home_m);
      if (v.contains("depth_m")) spec.depth_m = v.at("depth_m").get<double>();
      spec.external = v.at("external").get<bool>();
      if (v.contains("declarator_names")) v.at("declarator_names").get_to(spec.external_declarators);
      const json parts = v;
      for (const char* key : {"id", "home_m", "depth_m", "declarators", "behaviors", "external", "declarator_names"}) {
        v.erase(key);
      }
      v.get_to(spec.agent);
      if (!spec.external) resolve_parts(parts, where, source, spec, errors);  // its parts run elsewhere
      s.vehicles.push_back(std::move(spec));
    }
    where = "/mission";
    const json& m = doc.at("mission");
    m.at("t_max_s").get_to(s.mission.t_max_s);
    m.at("spin_up_s").get_to(s.mission.spin_up_s);
    m.at("control_period_s").get_to(s.mission.control_period_s);
    where = "";
    s.runs = doc.at("runs").get<std::uint32_t>();
    s.master_seed = doc.at("master_seed").get<std::uint64_t>();
  } catch (const json::exception& e) {
    // The schema should have caught this; if not, the schema and the
    // from_json of that folder disagree.
    throw ScenarioError({at(source, where, std::string("does not match the configuration structs: ") + e.what())});
  }

  // What a schema cannot say.
  const world::Area& area = s.world.area;
  if (!(area.x_min_m < area.x_max_m)) {
    errors.push_back(at(source, "/world/area/x_max_m", "expected x_max_m > x_min_m (" +
                                                           std::to_string(area.x_min_m) + "), found " +
                                                           std::to_string(area.x_max_m)));
  }
  if (!(area.y_min_m < area.y_max_m)) {
    errors.push_back(at(source, "/world/area/y_max_m", "expected y_max_m > y_min_m (" +
                                                           std::to_string(area.y_min_m) + "), found " +
                                                           std::to_string(area.y_max_m)));
  }
  if (errors.empty() && !inside(area, s.world.source_m)) {
    errors.push_back(at(source, "/world/source_m", "expected a point inside the area, found " +
                                                       doc.at("world").at("source_m").dump()));
  }
  std::set<std::string> ids;
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    const std::string base = "/vehicles/" + std::to_string(i);
    const VehicleSpec& v = s.vehicles[i];
    if (!ids.insert(v.id).second) {
      errors.push_back(at(source, base + "/id", "expected a unique vehicle id, found \"" + v.id + "\" again"));
    }
    if (!inside(area, v.home_m)) {
      errors.push_back(at(source, base + "/home_m",
                          "expected a point inside the area, found " + doc["vehicles"][i]["home_m"].dump()));
    }
    if (declarator_names(v).empty() && !v.declarators_listed) {  // a list is never empty (schema)
      errors.push_back(at(source, base, v.external ? "expected declarator_names (the external vehicle's declarators), found none"
                                                   : "expected at least one enabled declarator (siz_t or siz_f, or a declarators list), found none"));
    }
    if (v.agent.autopilot.speed_command_max_mps > v.agent.dynamics.speed_max_mps) {
      errors.push_back(at(source, base + "/autopilot/speed_command_max_mps",
                          "expected at most dynamics.speed_max_mps (" +
                              std::to_string(v.agent.dynamics.speed_max_mps) + "), found " +
                              std::to_string(v.agent.autopilot.speed_command_max_mps)));
    }
  }
  const double steps = s.mission.control_period_s / s.world.dt_s;
  if (std::fabs(steps - std::round(steps)) > 1e-6 * std::max(1.0, steps) || std::round(steps) < 1 ||
      std::round(steps) > vehicles::VehicleAgent::kMaxStepsPerPeriod) {
    errors.push_back(at(source, "/mission/control_period_s",
                        "expected a whole number (1 to " +
                            std::to_string(vehicles::VehicleAgent::kMaxStepsPerPeriod) +
                            ") of world steps dt_s = " + doc["world"]["dt_s"].dump() + ", found " +
                            doc["mission"]["control_period_s"].dump() + " (" + std::to_string(steps) +
                            " steps)"));
  }
  for (const SchemaProblem& p : work_limit_problems(s)) errors.push_back(at(source, p.pointer, p.message));
  if (doc.contains("expect")) {
    std::vector<std::string> declarators;
    for (const VehicleSpec& v : s.vehicles) {
      for (const std::string& name : declarator_names(v)) {
        if (std::find(declarators.begin(), declarators.end(), name) == declarators.end()) declarators.push_back(name);
      }
    }
    std::vector<SchemaProblem> problems;
    s.expect = expectations_from_json(doc.at("expect"), declarators, s.vehicles.size() > 1, problems);
    for (const SchemaProblem& p : problems) errors.push_back(at(source, p.pointer, p.message));
  }
  if (errors.empty()) {
    try {
      world::validate(s.world);
    } catch (const std::invalid_argument& e) {
      errors.push_back(at(source, "/world", e.what()));
    }
    try {
      world::validate(s.instruments);
    } catch (const std::invalid_argument& e) {
      errors.push_back(at(source, "/instruments", e.what()));
    }
    for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
      try {
        vehicles::validate(s.vehicles[i].agent);
      } catch (const std::invalid_argument& e) {
        errors.push_back(at(source, "/vehicles/" + std::to_string(i), e.what()));
      }
    }
  }
  if (!errors.empty()) throw ScenarioError(errors);
  return s;
}

json scenario_to_json(const Scenario& s) {
  json j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["world"] = s.world;
  j["instruments"] = s.instruments;
  json vehicles = json::array();
  for (const VehicleSpec& v : s.vehicles) {
    json jv = v.agent;
    if (v.external) {  // written only when set, so native scenarios keep their digest
      json groups = json::object();
      for (const char* g : kExternalVehicleGroups) groups[g] = jv.at(g);
      jv = std::move(groups);  // the only groups an external vehicle may carry (external_vehicles.h)
      jv["external"] = true;
      jv["declarator_names"] = v.external_declarators;
    } else {
      if (v.declarators_listed) {
        jv.erase("siz_t");
        jv.erase("siz_f");
        json list = json::array();
        for (const NamedPart& d : v.declarators) list.push_back({{"name", d.name}, {"params", d.params}});
        jv["declarators"] = std::move(list);
      }
      for (const auto& [layer, part] :
           {std::pair{"find_plume", &v.find_plume}, std::pair{"reacquire_plume", &v.reacquire_plume}}) {
        if (!*part) continue;
        jv.erase(layer);
        jv["behaviors"][layer] = {{"name", (*part)->name}, {"params", (*part)->params}};
      }
    }
    erase_unset_settings(jv);
    jv["id"] = v.id;
    jv["home_m"] = v.home_m;
    if (v.depth_m) jv["depth_m"] = *v.depth_m;
    vehicles.push_back(std::move(jv));
  }
  j["vehicles"] = std::move(vehicles);
  j["mission"] = {{"t_max_s", s.mission.t_max_s},
                  {"spin_up_s", s.mission.spin_up_s},
                  {"control_period_s", s.mission.control_period_s}};
  j["runs"] = s.runs;
  j["master_seed"] = s.master_seed;
  if (!s.expect.empty()) j["expect"] = expectations_to_json(s.expect);
  return j;
}

}  // namespace plume::scenarios
