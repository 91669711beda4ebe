#include "scenarios/schema_check.h"

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

namespace plume::scenarios {

namespace {

using nlohmann::json;

std::string escape_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::vector<std::string> split_pointer(const std::string& pointer) {
  std::vector<std::string> tokens;
  if (pointer.empty()) return tokens;
  std::size_t pos = 1;
  for (;;) {
    const std::size_t next = pointer.find('/', pos);
    std::string t = pointer.substr(pos, next == std::string::npos ? std::string::npos : next - pos);
    std::string u;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] == '~' && i + 1 < t.size()) {
        u += t[i + 1] == '1' ? '/' : '~';
        ++i;
      } else {
        u += t[i];
      }
    }
    tokens.push_back(u);
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return tokens;
}

std::string type_of(const json& v) {
  if (v.is_number_integer()) return "integer";
  if (v.is_number()) return "number";
  if (v.is_string()) return "string";
  if (v.is_boolean()) return "boolean";
  if (v.is_array()) return "array";
  if (v.is_object()) return "object";
  return "null";
}

bool type_matches(const std::string& wanted, const json& v) {
  const std::string t = type_of(v);
  return wanted == t || (wanted == "number" && t == "integer");
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Integral bounds print as integers (a seed bound of 2^63 - 1 stays readable).
std::string bound(const json& v) { return v.is_number_integer() ? v.dump() : num(v.get<double>()); }

std::string article(const std::string& type) {
  return (type == "integer" || type == "array" || type == "object") ? "an " + type : "a " + type;
}

}  // namespace

struct JsonSchema::Compiled {
  valijson::Schema schema;
};

JsonSchema::JsonSchema(json schema) : schema_(std::move(schema)), compiled_(std::make_unique<Compiled>()) {
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter adapter(schema_);
  try {
    parser.populateSchema(adapter, compiled_->schema);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("the scenario schema does not compile: ") + e.what());
  }
}

JsonSchema::~JsonSchema() = default;

const json& JsonSchema::resolve(const json& node) const {
  const json* n = &node;
  for (int depth = 0; depth < 16 && n->is_object() && n->contains("$ref"); ++depth) {
    const std::string ref = n->at("$ref").get<std::string>();
    if (ref.rfind("#", 0) != 0) throw std::runtime_error("only local $ref supported: " + ref);
    n = &schema_.at(json::json_pointer(ref.substr(1)));
  }
  return *n;
}

const json* JsonSchema::node_at(const std::string& pointer) const {
  const json* n = &resolve(schema_);
  for (const std::string& token : split_pointer(pointer)) {
    if (n->contains("properties") && n->at("properties").contains(token)) {
      n = &resolve(n->at("properties").at(token));
    } else if (n->contains("items") && n->at("items").is_object()) {
      n = &resolve(n->at("items"));
    } else if (n->contains("additionalProperties") && n->at("additionalProperties").is_object()) {
      n = &resolve(n->at("additionalProperties"));  // a map's values (the expect block's metrics)
    } else {
      return nullptr;
    }
  }
  return n;
}

void JsonSchema::fill(const json& raw_node, json& value) const {
  const json& node = resolve(raw_node);
  if (value.is_object() && node.contains("properties")) {
    for (const auto& [key, raw_sub] : node.at("properties").items()) {
      const json& sub = resolve(raw_sub);
      if (!value.contains(key)) {
        if (sub.contains("default")) {
          value[key] = sub.at("default");
        } else if (sub.value("type", "") == "object" && sub.contains("properties") && !sub.contains("required")) {
          value[key] = json::object();  // an object with required keys cannot be made up
        } else {
          continue;
        }
      }
      fill(sub, value[key]);
    }
  } else if (value.is_array() && node.contains("items") && node.at("items").is_object()) {
    for (json& item : value) fill(node.at("items"), item);
  }
}

void JsonSchema::fill_defaults(json& doc) const { fill(schema_, doc); }

void JsonSchema::unknown(const json& raw_node, const json& value, const std::string& pointer,
                         std::vector<SchemaProblem>& out) const {
  const json& node = resolve(raw_node);
  if (value.is_object() && node.contains("properties")) {
    const json& props = node.at("properties");
    const bool closed = node.contains("additionalProperties") && node.at("additionalProperties") == false;
    for (const auto& [key, sub] : value.items()) {
      const std::string child = pointer + "/" + escape_token(key);
      if (props.contains(key)) {
        unknown(props.at(key), sub, child, out);
      } else if (closed) {
        std::vector<std::string> names;
        for (const auto& [name, ignored] : props.items()) names.push_back(name);
        std::string message = "unknown key \"" + key + "\"";
        if (auto near = closest_name(key, names)) {
          message += "; did you mean \"" + *near + "\"?";
        } else {
          std::string list;
          for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
          message += "; allowed here: " + list;
        }
        out.push_back({child, message});
      }
    }
  } else if (value.is_array() && node.contains("items") && node.at("items").is_object()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      unknown(node.at("items"), value[i], pointer + "/" + std::to_string(i), out);
    }
  }
}

std::vector<SchemaProblem> JsonSchema::unknown_keys(const json& doc) const {
  std::vector<SchemaProblem> out;
  unknown(schema_, doc, "", out);
  return out;
}

std::string JsonSchema::describe(const std::string& pointer, const json& doc,
                                 const std::string& fallback) const {
  const json* node = node_at(pointer);
  const json* value = nullptr;
  try {
    value = &doc.at(json::json_pointer(pointer));
  } catch (const json::exception&) {
    value = nullptr;
  }
  if (!node || !value) return fallback;
  const std::string title = node->contains("title") ? " (" + node->at("title").get<std::string>() + ")" : "";
  const std::string found = ", found " + found_text(*value);

  if (node->contains("type")) {
    const json& t = node->at("type");
    std::vector<std::string> types;
    if (t.is_string()) types.push_back(t.get<std::string>());
    if (t.is_array()) {
      for (const auto& e : t) types.push_back(e.get<std::string>());
    }
    if (std::none_of(types.begin(), types.end(), [&](const std::string& w) { return type_matches(w, *value); })) {
      std::string expected;
      for (const auto& w : types) expected += (expected.empty() ? "" : " or ") + article(w);
      return "expected " + expected + title + found;
    }
  }
  if (value->is_number()) {
    const double v = value->get<double>();
    std::string lo = "-inf", hi = "inf";
    char lo_b = '[', hi_b = ']';
    if (node->contains("minimum")) lo = bound(node->at("minimum"));
    if (node->contains("exclusiveMinimum")) {
      lo = bound(node->at("exclusiveMinimum"));
      lo_b = '(';
    }
    if (node->contains("maximum")) hi = bound(node->at("maximum"));
    if (node->contains("exclusiveMaximum")) {
      hi = bound(node->at("exclusiveMaximum"));
      hi_b = ')';
    }
    const bool below = (node->contains("minimum") && v < node->at("minimum").get<double>()) ||
                       (node->contains("exclusiveMinimum") && v <= node->at("exclusiveMinimum").get<double>());
    const bool above = (node->contains("maximum") && v > node->at("maximum").get<double>()) ||
                       (node->contains("exclusiveMaximum") && v >= node->at("exclusiveMaximum").get<double>());
    if (below || above) {
      return "expected " + article(node->value("type", "") == "integer" ? "integer" : "number") + " in " + lo_b + lo +
             ", " + hi + hi_b + title + found;
    }
  }
  if (value->is_string()) {
    const auto n = value->get<std::string>().size();
    if (node->contains("minLength") && n < node->at("minLength").get<std::size_t>()) {
      return "expected a string of at least " + node->at("minLength").dump() + " characters" + title + found;
    }
    if (node->contains("maxLength") && n > node->at("maxLength").get<std::size_t>()) {
      return "expected a string of at most " + node->at("maxLength").dump() + " characters" + title + found;
    }
    if (node->contains("pattern")) {
      return "expected a string matching " + node->at("pattern").get<std::string>() + title + found;
    }
  }
  if (value->is_array()) {
    const auto n = value->size();
    const bool few = node->contains("minItems") && n < node->at("minItems").get<std::size_t>();
    const bool many = node->contains("maxItems") && n > node->at("maxItems").get<std::size_t>();
    if (few || many) {
      const std::string lo = node->contains("minItems") ? node->at("minItems").dump() : "0";
      const std::string hi = node->contains("maxItems") ? node->at("maxItems").dump() : "any number of";
      return "expected an array of " + (lo == hi ? lo : lo + " to " + hi) + " items" + title + ", found " +
             std::to_string(n) + " items";
    }
  }
  if (value->is_object() && node->contains("required")) {
    for (const auto& key : node->at("required")) {
      if (!value->contains(key.get<std::string>())) return "missing required key " + key.dump() + title;
    }
  }
  if (node->contains("enum")) return "expected one of " + node->at("enum").dump() + title + found;
  return fallback + found;
}

std::vector<SchemaProblem> JsonSchema::validate(const json& doc) const {
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter adapter(doc);
  if (validator.validate(compiled_->schema, adapter, &results)) return {};

  // valijson reports each failure on every enclosing level too; keep the
  // deepest ones, where the user has to look.
  std::vector<std::pair<std::string, std::string>> errors;
  for (const auto& e : results) {
    std::string pointer;
    for (const std::string& c : e.context) {
      if (c == "<root>") continue;
      const std::string token = c.size() >= 2 && c.front() == '[' && c.back() == ']' ? c.substr(1, c.size() - 2) : c;
      pointer += "/" + escape_token(token);
    }
    errors.emplace_back(pointer, e.description);
  }
  std::vector<SchemaProblem> out;
  std::set<std::string> seen;
  for (const auto& error : errors) {
    // Named references, not structured bindings: C++17 lambdas cannot capture
    // those (clang refuses; the fuzz build uses clang).
    const std::string& pointer = error.first;
    const std::string& description = error.second;
    const bool has_deeper = std::any_of(errors.begin(), errors.end(), [&](const auto& other) {
      return other.first.size() > pointer.size() && other.first.compare(0, pointer.size(), pointer) == 0 &&
             other.first[pointer.size()] == '/';
    });
    if (has_deeper || !seen.insert(pointer).second) continue;
    out.push_back({pointer, describe(pointer, doc, description)});
  }
  return out;
}

std::vector<SchemaProblem> non_finite_numbers(const json& doc) {
  std::vector<SchemaProblem> out;
  struct Walk {
    std::vector<SchemaProblem>& out;
    void operator()(const json& v, const std::string& pointer) const {
      if (v.is_number_float() && !std::isfinite(v.get<double>())) {
        out.push_back({pointer, "expected a finite number, found " + num(v.get<double>())});
      } else if (v.is_object()) {
        for (const auto& [k, sub] : v.items()) (*this)(sub, pointer + "/" + escape_token(k));
      } else if (v.is_array()) {
        for (std::size_t i = 0; i < v.size(); ++i) (*this)(v[i], pointer + "/" + std::to_string(i));
      }
    }
  };
  Walk{out}(doc, "");
  return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_d = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string found_text(const json& value) {
  std::string s = value.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

}  // namespace plume::scenarios
