#pragma once
// The grid of a parameter sweep (pure: nlohmann::json and the standard
// library). Each `--set POINTER=v1,v2,…` names a value in the resolved
// scenario (every default filled in) by its JSON pointer (RFC 6901, e.g.
// /vehicles/0/siz_f/epsilon_m) and the values it takes; the grid is every
// combination, the first parameter varying slowest.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace plume::scenarios {

struct SweepParameter {
  std::string pointer;
  std::vector<nlohmann::json> values;
};

// Parses "POINTER=v1,v2,…". Each value is JSON (6, 0.5, true, "3d", [80, -30]);
// a bare word that is not JSON is a string (3d). Commas inside brackets or
// quotes do not split. Throws std::invalid_argument naming what is wrong.
SweepParameter parse_sweep_parameter(const std::string& text);

struct SweepPoint {
  std::size_t index = 0;
  std::vector<nlohmann::json> values;  // one per parameter, in parameter order
  std::string label;                   // "epsilon_m=4 n_min=6" (last pointer token = value)
  std::string folder;                  // "003_epsilon_m-4_n_min-6": the point's results folder name
};

// A value as labels and tables print it: a string bare, anything else as JSON.
std::string sweep_value_text(const nlohmann::json& value);

std::vector<SweepPoint> sweep_grid(const std::vector<SweepParameter>& parameters);

// The resolved scenario with the point's values set. Throws
// std::invalid_argument when a pointer names nothing in the scenario.
nlohmann::json apply_sweep_point(const nlohmann::json& resolved_scenario,
                                 const std::vector<SweepParameter>& parameters, const SweepPoint& point);

}  // namespace plume::scenarios
