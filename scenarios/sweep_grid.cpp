#include "scenarios/sweep_grid.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace plume::scenarios {

namespace {

using nlohmann::json;

// Splits at commas outside brackets, braces and double quotes.
std::vector<std::string> split_top_level(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (quoted) {
      if (c == '\\' && i + 1 < s.size()) {
        cur += c;
        cur += s[++i];
        continue;
      }
      if (c == '"') quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  out.push_back(cur);
  return out;
}

std::string last_token(const std::string& pointer) {
  const auto slash = pointer.rfind('/');
  return slash == std::string::npos ? pointer : pointer.substr(slash + 1);
}

// A value as a file-name fragment: letters, digits, '.', '_' and '-' kept,
// everything else '_'.
std::string slug(const std::string& text) {
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    out += std::isalnum(u) || c == '.' || c == '-' || c == '_' ? c : '_';
  }
  return out.substr(0, 40);
}

}  // namespace

std::string sweep_value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

SweepParameter parse_sweep_parameter(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || text[0] != '/') {
    throw std::invalid_argument("--set: expected POINTER=v1,v2,… with a JSON pointer such as "
                                "/vehicles/0/siz_f/epsilon_m, found \"" + text + "\"");
  }
  SweepParameter p;
  p.pointer = text.substr(0, eq);
  try {
    (void)json::json_pointer(p.pointer);
  } catch (const json::exception&) {
    throw std::invalid_argument("--set: \"" + p.pointer + "\" is not a JSON pointer (RFC 6901)");
  }
  const std::string values = text.substr(eq + 1);
  for (const std::string& token : split_top_level(values)) {
    if (token.empty()) throw std::invalid_argument("--set " + p.pointer + ": empty value in \"" + values + "\"");
    json v;
    try {
      v = json::parse(token);
    } catch (const json::exception&) {
      v = token;  // a bare word: a string
    }
    if (v.is_number_float() && !std::isfinite(v.get<double>())) {
      throw std::invalid_argument("--set " + p.pointer + ": expected a finite number, found " + token);
    }
    for (const json& seen : p.values) {
      if (seen == v) throw std::invalid_argument("--set " + p.pointer + ": value " + token + " given twice");
    }
    p.values.push_back(std::move(v));
  }
  return p;
}

std::vector<SweepPoint> sweep_grid(const std::vector<SweepParameter>& parameters) {
  std::vector<SweepPoint> grid;
  if (parameters.empty()) return grid;
  std::size_t total = 1;
  for (const auto& p : parameters) total *= p.values.size();
  for (std::size_t index = 0; index < total; ++index) {
    SweepPoint point;
    point.index = index;
    std::size_t rest = index;
    std::vector<std::size_t> picks(parameters.size());
    for (std::size_t k = parameters.size(); k-- > 0;) {
      picks[k] = rest % parameters[k].values.size();
      rest /= parameters[k].values.size();
    }
    char number[24];
    std::snprintf(number, sizeof number, "%03zu", index);
    point.folder = number;
    for (std::size_t k = 0; k < parameters.size(); ++k) {
      const json& v = parameters[k].values[picks[k]];
      point.values.push_back(v);
      const std::string name = last_token(parameters[k].pointer);
      point.label += (k ? " " : "") + name + "=" + sweep_value_text(v);
      point.folder += "_" + slug(name) + "-" + slug(sweep_value_text(v));
    }
    grid.push_back(std::move(point));
  }
  return grid;
}

json apply_sweep_point(const json& resolved_scenario, const std::vector<SweepParameter>& parameters,
                       const SweepPoint& point) {
  json j = resolved_scenario;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const json::json_pointer ptr(parameters[k].pointer);
    if (!j.contains(ptr)) {
      throw std::invalid_argument("--set " + parameters[k].pointer +
                                  ": names nothing in the scenario (with its defaults filled in)");
    }
    j[ptr] = point.values[k];
  }
  return j;
}

}  // namespace plume::scenarios
