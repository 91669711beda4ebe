#include "scenarios/named_registry.h"

#include <regex>

namespace plume::scenarios::registry_detail {

using nlohmann::json;

void check_new_type(const std::string& kind, const std::string& name, bool has_make,
                    const std::vector<std::string>& taken) {
  // The DDS key SourceDeclaration.declarator is string<32>.
  static const std::regex kName("[a-z][a-z0-9_]{0,30}");
  if (!std::regex_match(name, kName)) {
    throw std::invalid_argument("a " + kind + " name must match [a-z][a-z0-9_]{0,30}, found \"" + name + "\"");
  }
  for (const std::string& t : taken) {
    if (t == name) throw std::invalid_argument("the " + kind + " \"" + name + "\" is registered already");
  }
  if (!has_make) throw std::invalid_argument("the " + kind + " \"" + name + "\" has no make function");
}

void throw_sealed(const std::string& kind, const std::string& name) {
  throw std::logic_error("the " + kind + " \"" + name +
                         "\" is registered too late: register before plume::app::run_host()");
}

std::vector<SchemaProblem> resolve_params(const JsonSchema& schema, const std::function<void(const json&)>& check,
                                          json& params) {
  std::vector<SchemaProblem> problems = non_finite_numbers(params);
  for (SchemaProblem& p : schema.unknown_keys(params)) problems.push_back(std::move(p));
  if (!problems.empty()) return problems;
  schema.fill_defaults(params);
  problems = schema.validate(params);
  if (problems.empty() && check) {
    try {
      check(params);
    } catch (const std::invalid_argument& e) {
      problems.push_back({"", e.what()});
    }
  }
  return problems;
}

std::string unknown_name_message(const std::string& kind, const std::string& name,
                                 const std::vector<std::string>& known) {
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  std::string message = "expected a registered " + kind + " (" + list + "), found \"" + name + "\"";
  if (auto near = closest_name(name, known)) message += "; did you mean \"" + *near + "\"?";
  return message;
}

std::string default_label(const json& params) {
  std::string label;
  for (const auto& [key, value] : params.items()) {
    label += (label.empty() ? "" : ", ") + key + " = " + (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return label;
}

}  // namespace plume::scenarios::registry_detail
