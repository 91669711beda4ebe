#pragma once
// JSON Schema (draft-07) helpers for scenario files: defaults from the schema,
// unknown keys with a did-you-mean, non-finite numbers, and valijson's
// verdict turned into messages that name the JSON path (RFC 6901 pointer, e.g.
// /vehicles/0/siz_f/epsilon_m), what was expected and what was found.
// The schema may use local "$ref": "#/definitions/..." only.

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace plume::scenarios {

struct SchemaProblem {
  std::string pointer;  // "" is the document root
  std::string message;
};

class JsonSchema {
 public:
  // Throws std::runtime_error if valijson cannot compile the schema.
  explicit JsonSchema(nlohmann::json schema);
  ~JsonSchema();
  JsonSchema(const JsonSchema&) = delete;
  JsonSchema& operator=(const JsonSchema&) = delete;

  const nlohmann::json& schema() const { return schema_; }

  // Adds every absent property that has a "default" (objects without one are
  // created empty when they have properties and no required keys), recursing
  // into objects and array items.
  void fill_defaults(nlohmann::json& doc) const;

  // Keys not allowed by "additionalProperties": false, with the closest
  // allowed name when one is near (edit distance).
  std::vector<SchemaProblem> unknown_keys(const nlohmann::json& doc) const;

  // Everything else the schema rejects (types, ranges, patterns, required keys).
  std::vector<SchemaProblem> validate(const nlohmann::json& doc) const;

  // The schema node that describes the value at `pointer` ($refs followed), if any.
  const nlohmann::json* node_at(const std::string& pointer) const;

 private:
  const nlohmann::json& resolve(const nlohmann::json& node) const;
  void fill(const nlohmann::json& node, nlohmann::json& value) const;
  void unknown(const nlohmann::json& node, const nlohmann::json& value, const std::string& pointer,
               std::vector<SchemaProblem>& out) const;
  std::string describe(const std::string& pointer, const nlohmann::json& doc,
                       const std::string& fallback) const;

  nlohmann::json schema_;
  struct Compiled;
  std::unique_ptr<Compiled> compiled_;
};

// Numbers that are NaN or infinite (possible only in documents built in code;
// the JSON parser already rejects them in text).
std::vector<SchemaProblem> non_finite_numbers(const nlohmann::json& doc);

// Levenshtein distance.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `name` if it is close enough to be a likely typo
// (distance <= max(2, |name| / 3)).
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

// A short rendering of a found value for messages (long values abbreviated).
std::string found_text(const nlohmann::json& value);

}  // namespace plume::scenarios
