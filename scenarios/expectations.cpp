#include "scenarios/expectations.h"
#include "scenarios/json_whole.h"

#include <cstdio>

#include "scenarios/results_summary.h"
#include "scenarios/xml_escape.h"

namespace plume::scenarios {

namespace {

using nlohmann::json;

constexpr const char* kSwarm = "swarm";

// Shares of the runs, interval computed here (Wilson) from the counts.
constexpr const char* kRunShares[][2] = {
    {"spurious_rate", "spurious"}, {"over_time_rate", "over_time"}, {"lost_rate", "lost"},
    {"search_ended_rate", "search_ended"}};
// Shares of the successes; summary.json carries their intervals.
constexpr const char* kBinShares[][2] = {
    {"within_2m_share", "within_2m"}, {"within_2_5m_share", "within_2_5m"}, {"within_5_10m_share", "within_5_10m"}};
// Figures summary.json carries with a `_ci95` interval beside them.
constexpr const char* kDirect[] = {"success_rate", "mean_dx_m", "mean_dy_m", "mean_error_m",
                                   "mean_time_to_declare_s", "mean_t_from_home_s"};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string escape_pointer_token(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

std::optional<double> number_at(const json& row, const std::string& key) {
  const auto it = row.find(key);
  if (it == row.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

// The figure and its interval for one metric of one summary row.
void figure_of(const json& row, const std::string& metric, bool swarm, std::optional<double>& value,
               std::optional<Interval>& interval) {
  if (!swarm) {
    for (const auto& [m, count] : kRunShares) {
      if (metric != m) continue;
      const auto runs = whole_number_at<std::uint32_t>(row, "runs");
      const auto k = whole_number_at<std::uint32_t>(row, count);
      if (runs) value = static_cast<double>(k) / runs;
      interval = wilson_interval(k, runs);
      return;
    }
    for (const auto& [m, count] : kBinShares) {
      if (metric != m) continue;
      value = share_of_successes(row, count);
      interval = interval_from_json(row, std::string(m) + "_ci95");
      return;
    }
  }
  value = number_at(row, metric);
  interval = interval_from_json(row, metric + "_ci95");
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

std::string keys_of(const json& object) {
  std::vector<std::string> names;
  for (const auto& [k, v] : object.items()) names.push_back(k);
  return joined(names);
}

}  // namespace

std::string Expectation::pointer() const {
  std::string p = "/expect/" + escape_pointer_token(group);
  if (group == kSwarm) p += "/" + escape_pointer_token(name);
  return p + "/" + escape_pointer_token(metric);
}

std::string Expectation::bounds_text() const {
  if (min && max) return "in [" + num(*min) + ", " + num(*max) + "]";
  if (min) return "≥ " + num(*min);
  return "≤ " + num(*max);
}

std::vector<std::string> declarator_metrics() {
  std::vector<std::string> out(std::begin(kDirect), std::end(kDirect));
  for (const auto& s : kRunShares) out.emplace_back(s[0]);
  for (const auto& s : kBinShares) out.emplace_back(s[0]);
  return out;
}

std::vector<std::string> swarm_metrics() {
  // Every scalar figure of a swarm row of summary.json, read off the writer
  // itself so the two lists cannot drift apart.
  std::vector<std::string> out;
  const nlohmann::ordered_json row = swarm_summary_to_json(SwarmSummary{});
  for (const auto& [k, v] : row.items()) {
    const bool interval = k.size() > 5 && k.compare(k.size() - 5, 5, "_ci95") == 0;
    if (!interval && (v.is_number() || v.is_null())) out.push_back(k);
  }
  return out;
}

std::vector<Expectation> expectations_from_json(const json& block, const std::vector<std::string>& declarators,
                                                bool swarm, std::vector<SchemaProblem>& problems) {
  std::vector<Expectation> out;
  if (!block.is_object()) return out;
  const std::vector<std::string> decl_metrics = declarator_metrics();
  const std::vector<std::string> sw_metrics = swarm_metrics();
  auto known = [](const std::vector<std::string>& names, const std::string& n) {
    for (const auto& x : names)
      if (x == n) return true;
    return false;
  };
  auto add_rows = [&](const std::string& group, const std::string& name, const json& metrics,
                      const std::vector<std::string>& allowed) {
    for (const auto& [metric, bounds] : metrics.items()) {
      Expectation e;
      e.group = group;
      e.name = name;
      e.metric = metric;
      if (!known(allowed, metric)) {
        std::string message = "unknown metric \"" + metric + "\"";
        if (auto near = closest_name(metric, allowed)) {
          message += "; did you mean \"" + *near + "\"?";
        } else {
          message += "; allowed here: " + joined(allowed);
        }
        problems.push_back({e.pointer(), message});
        continue;
      }
      if (bounds.contains("min")) e.min = bounds.at("min").get<double>();
      if (bounds.contains("max")) e.max = bounds.at("max").get<double>();
      e.judge = bounds.value("judge", std::string("value")) == "interval" ? Judge::kInterval : Judge::kValue;
      if (e.min && e.max && *e.min > *e.max) {
        problems.push_back({e.pointer(), "expected min ≤ max, found min " + num(*e.min) + " > max " + num(*e.max)});
        continue;
      }
      out.push_back(std::move(e));
    }
  };
  for (const auto& [group, metrics] : block.items()) {
    if (group == kSwarm) {
      if (!swarm) {
        problems.push_back({"/expect/swarm", "expected a scenario of two or more vehicles for swarm expectations, "
                                             "found one vehicle"});
        continue;
      }
      std::vector<std::string> groups{kAllDeclarators};
      groups.insert(groups.end(), declarators.begin(), declarators.end());
      for (const auto& [name, rows] : metrics.items()) {
        if (!known(groups, name)) {
          problems.push_back({"/expect/swarm/" + escape_pointer_token(name),
                              "unknown swarm group \"" + name + "\"; expected one of " + joined(groups)});
          continue;
        }
        add_rows(group, name, rows, sw_metrics);
      }
      continue;
    }
    if (!known(declarators, group)) {
      problems.push_back({"/expect/" + escape_pointer_token(group), "expected a declarator a vehicle runs (" +
                                                                         joined(declarators) + ") or \"swarm\", found \"" +
                                                                         group + "\""});
      continue;
    }
    add_rows(group, group, metrics, decl_metrics);
  }
  return out;
}

json expectations_to_json(const std::vector<Expectation>& expectations) {
  json block = json::object();
  for (const Expectation& e : expectations) {
    json b = json::object();
    if (e.min) b["min"] = *e.min;
    if (e.max) b["max"] = *e.max;
    b["judge"] = e.judge == Judge::kInterval ? "interval" : "value";
    if (e.group == kSwarm) {
      block[kSwarm][e.name][e.metric] = b;
    } else {
      block[e.group][e.metric] = b;
    }
  }
  return block;
}

std::vector<ExpectationResult> check_expectations(const std::vector<Expectation>& expectations,
                                                  const json& summary_file) {
  std::vector<ExpectationResult> out;
  for (const Expectation& e : expectations) {
    ExpectationResult r;
    r.expectation = e;
    const bool swarm = e.group == kSwarm;
    const json* section = nullptr;
    const char* where = swarm ? "swarm" : "declarators";
    if (summary_file.contains(where) && summary_file.at(where).contains(e.name)) {
      section = &summary_file.at(where).at(e.name);
    }
    if (!section) {
      r.detail = "no " + std::string(swarm ? "swarm group" : "declarator") + " \"" + e.name +
                 "\" in summary.json (present: " +
                 (summary_file.contains(where) ? keys_of(summary_file.at(where)) : std::string("none")) + ")";
      out.push_back(std::move(r));
      continue;
    }
    figure_of(*section, e.metric, swarm, r.value, r.interval);
    if (!r.value) {
      r.detail = "no value (no run gave this figure)";
      out.push_back(std::move(r));
      continue;
    }
    const bool on_interval = e.judge == Judge::kInterval && r.interval;
    const double low = on_interval ? r.interval->hi : *r.value;   // compared with min
    const double high = on_interval ? r.interval->lo : *r.value;  // compared with max
    r.passed = (!e.min || low >= *e.min) && (!e.max || high <= *e.max);
    r.detail = num(*r.value);
    if (r.interval) r.detail += " [" + num(r.interval->lo) + ", " + num(r.interval->hi) + "]";
    if (e.judge == Judge::kInterval) {
      r.detail += r.interval ? " (judged on the 95 % interval)" : " (no interval: judged on the value)";
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::string expectation_line(const ExpectationResult& r) {
  const Expectation& e = r.expectation;
  std::string who = e.group == kSwarm ? "swarm " + e.name : e.name;
  return "expect " + who + " " + e.metric + " " + e.bounds_text() + ": " + r.detail +
         (r.passed ? " ok" : " FAILED");
}

std::string junit_xml(const std::string& scenario, const std::vector<ExpectationResult>& results) {
  std::size_t failures = 0;
  for (const auto& r : results) failures += r.passed ? 0 : 1;
  const std::string counts =
      " tests=\"" + std::to_string(results.size()) + "\" failures=\"" + std::to_string(failures) + "\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"plume expectations\"" + counts + ">\n";
  x += "  <testsuite name=\"" + xml_escape(scenario) + "\"" + counts + ">\n";
  for (const auto& r : results) {
    const Expectation& e = r.expectation;
    const std::string cls = scenario + "." + (e.group == kSwarm ? "swarm." + e.name : e.name);
    x += "    <testcase classname=\"" + xml_escape(cls) + "\" name=\"" +
         xml_escape(e.metric + " " + e.bounds_text()) + "\">\n";
    if (!r.passed) {
      x += "      <failure message=\"" + xml_escape(r.detail) + "\">" + xml_escape(expectation_line(r) + " (" +
                                                                                  e.pointer() + ")") +
           "</failure>\n";
    } else {
      x += "      <system-out>" + xml_escape(r.detail) + "</system-out>\n";
    }
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

}  // namespace plume::scenarios
