#pragma once
// Scenario expectations: the optional "expect" block of a scenario says what
// its batch must show, e.g.
//   "expect": {"siz_f": {"success_rate": {"min": 0.95},
//                        "mean_error_m": {"max": 1.0, "judge": "interval"}},
//              "swarm": {"all_declarators": {"consensus_success_rate": {"min": 0.9}}}}
// and is checked against summary.json after a whole batch (plume run, not a
// shard) and after plume merge. Pure: nlohmann::json and the standard library.
//
// Judging: "value" (the default) compares the batch's figure itself;
// "interval" compares its 95 % interval, so only a figure significantly
// outside the bound fails (min: the upper bound must reach min; max: the lower
// bound must be at most max) — for CI that must not fail on sampling noise.

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "scenarios/confidence.h"
#include "scenarios/schema_check.h"

namespace plume::scenarios {

enum class Judge { kValue, kInterval };

struct Expectation {
  std::string group;   // a declarator name, or "swarm"
  std::string name;    // for "swarm": the swarm group (all_declarators or a declarator); else = group
  std::string metric;  // a figure of summary.json (metrics_for())
  std::optional<double> min, max;
  Judge judge = Judge::kValue;

  std::string pointer() const;  // where it stands in the scenario, e.g. /expect/siz_f/success_rate
  std::string bounds_text() const;  // "≥ 0.95", "≤ 1", "in [0.5, 1.05]"
};

// The metric names an expectation may use, per declarator or per swarm group.
std::vector<std::string> declarator_metrics();
std::vector<std::string> swarm_metrics();

// Parses a schema-checked "expect" block. Problems a schema cannot see (an
// unknown metric, with the nearest name; a declarator no vehicle runs; a
// swarm block for one vehicle; min above max) are appended to `problems`.
std::vector<Expectation> expectations_from_json(const nlohmann::json& block,
                                                const std::vector<std::string>& declarators, bool swarm,
                                                std::vector<SchemaProblem>& problems);
nlohmann::json expectations_to_json(const std::vector<Expectation>& expectations);

struct ExpectationResult {
  Expectation expectation;
  bool passed = false;
  std::optional<double> value;
  std::optional<Interval> interval;
  std::string detail;  // e.g. "0.990 [0.982, 0.995]", or why there is no value
};

// Judges each expectation on the content of a summary.json.
std::vector<ExpectationResult> check_expectations(const std::vector<Expectation>& expectations,
                                                  const nlohmann::json& summary_file);

// One line per expectation: "expect siz_f success_rate ≥ 0.95: 0.990 [0.982, 0.995] ok".
std::string expectation_line(const ExpectationResult& r);

// JUnit XML: one testsuite (the scenario), one testcase per expectation.
std::string junit_xml(const std::string& scenario, const std::vector<ExpectationResult>& results);

}  // namespace plume::scenarios
