#pragma once
// Parts of a vehicle found by name from the scenario: one registry per kind
// (declarators: declarator_registry.h; replaced Find-Plume / Reacquire-Plume
// layers: behavior_registry.h). A registered type brings the JSON Schema of
// its "params" object (draft-07, defaults included) and may add checks a
// schema cannot express, so `plume validate` and the loader report a bad
// parameter like any other scenario error: file, JSON path, expected, found.
//
// A host fills the registries before it runs anything; plume::app::run_host
// seals them before it parses the command line, and a registration after
// that throws. Sealed, they are read-only: concurrent runs share them without
// locks, and what a run constructs depends on the scenario alone.

#include <nlohmann/json.hpp>

#include <deque>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/schema_check.h"

namespace plume::scenarios {

template <class Product>
struct PartType {
  // [a-z][a-z0-9_]{0,30}: a scenario names the type by it; a declarator's
  // name() must return it (it names the declarator on the wire and in results).
  std::string name;
  // JSON Schema of the params object; {"type": "object"} if it takes none.
  nlohmann::json params_schema = {{"type", "object"}, {"additionalProperties", false}};
  // Optional: checks the schema cannot say; throws std::invalid_argument
  // whose message names the parameter and what was expected.
  std::function<void(const nlohmann::json& params)> check;
  // Optional: Table I's parameter text, e.g. "ε_F = 6 m, N_min = 6"; none:
  // "key = value" for every parameter.
  std::function<std::string(const nlohmann::json& params)> label;
  // One part for one vehicle of one run; params complete (defaults filled) and checked.
  std::function<std::unique_ptr<Product>(const nlohmann::json& params)> make;
};

namespace registry_detail {
// Throws std::invalid_argument for a malformed or taken name or a missing maker.
void check_new_type(const std::string& kind, const std::string& name, bool has_make,
                    const std::vector<std::string>& taken);
[[noreturn]] void throw_sealed(const std::string& kind, const std::string& name);
// Fills defaults into params and returns what the schema and the check
// reject; pointers are relative to params ("" is params itself).
std::vector<SchemaProblem> resolve_params(const JsonSchema& schema,
                                          const std::function<void(const nlohmann::json&)>& check,
                                          nlohmann::json& params);
// "expected a registered declarator (a, b, c), found \"x\"; did you mean \"y\"?"
std::string unknown_name_message(const std::string& kind, const std::string& name,
                                 const std::vector<std::string>& known);
// "key = value, ..." over params.
std::string default_label(const nlohmann::json& params);
}  // namespace registry_detail

template <class Product>
class NamedRegistry {
 public:
  // kind names the registry in messages ("declarator", "Find-Plume behavior").
  explicit NamedRegistry(std::string kind) : kind_(std::move(kind)) {}

  // Throws std::invalid_argument (bad or taken name, no maker, a schema
  // valijson cannot compile) or std::logic_error once sealed.
  void add(PartType<Product> type) {
    if (sealed_) registry_detail::throw_sealed(kind_, type.name);
    registry_detail::check_new_type(kind_, type.name, static_cast<bool>(type.make), names());
    std::unique_ptr<JsonSchema> schema;
    try {
      schema = std::make_unique<JsonSchema>(type.params_schema);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument("the params schema of the " + kind_ + " \"" + type.name + "\": " + e.what());
    }
    entries_.push_back(Entry{std::move(type), std::move(schema)});
  }
  void seal() { sealed_ = true; }
  bool contains(std::string_view name) const { return find(name) != nullptr; }
  // Registration order.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.type.name);
    return out;
  }
  const std::string& kind() const { return kind_; }

  // An unknown name is one problem at "" ; otherwise as resolve_params.
  std::vector<SchemaProblem> resolve(const std::string& name, nlohmann::json& params) const {
    const Entry* e = find(name);
    if (!e) return {{"", registry_detail::unknown_name_message(kind_, name, names())}};
    return registry_detail::resolve_params(*e->schema, e->type.check, params);
  }
  // params as resolve() left them. Throws std::invalid_argument for an unknown name.
  std::unique_ptr<Product> make(const std::string& name, const nlohmann::json& params) const {
    std::unique_ptr<Product> p = at(name).type.make(params);
    if (!p) throw std::logic_error("the " + kind_ + " \"" + name + "\" made nothing");
    return p;
  }
  std::string label(const std::string& name, const nlohmann::json& params) const {
    const Entry& e = at(name);
    return e.type.label ? e.type.label(params) : registry_detail::default_label(params);
  }

 private:
  struct Entry {
    PartType<Product> type;
    std::unique_ptr<JsonSchema> schema;
  };
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_) {
      if (e.type.name == name) return &e;
    }
    return nullptr;
  }
  const Entry& at(const std::string& name) const {
    const Entry* e = find(name);
    if (!e) throw std::invalid_argument(registry_detail::unknown_name_message(kind_, name, names()));
    return *e;
  }

  std::string kind_;
  std::deque<Entry> entries_;  // a deque: entries never move, names stay valid
  bool sealed_ = false;
};

}  // namespace plume::scenarios
