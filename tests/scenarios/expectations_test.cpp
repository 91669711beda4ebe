// Scenario expectations: parsing and its messages, judging on the value and
// on the interval, JUnit output, and `plume run` / `plume merge` as CI uses them.
#include "scenarios/expectations.h"

#include <gtest/gtest.h>

#include <string>

#include "plume_command.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"
#include "test_paths.h"

namespace plume::scenarios {
namespace {

using nlohmann::json;
using testing::plume;
using testing::scratch_dir;
using testing::slurp_file;
using testing::write_json;

std::string errors_of(const json& doc) {
  try {
    scenario_from_json(doc, "e.json");
  } catch (const ScenarioError& e) {
    std::string all;
    for (const auto& m : e.messages()) all += m + "\n";
    return all;
  }
  return "";
}

json one_vehicle(json expect) {
  return {{"name", "x"}, {"vehicles", json::array({{{"id", "auv1"}}})}, {"runs", 3}, {"expect", std::move(expect)}};
}

TEST(Expectations, ParseNamesEveryProblemWithItsPath) {
  EXPECT_HAS(errors_of(one_vehicle({{"siz_f", {{"sucess_rate", {{"min", 0.9}}}}}})),
             "e.json: /expect/siz_f/sucess_rate: unknown metric \"sucess_rate\"; did you mean \"success_rate\"?");
  EXPECT_HAS(errors_of(one_vehicle({{"siz_q", {{"success_rate", {{"min", 0.9}}}}}})),
             "e.json: /expect/siz_q: expected a declarator a vehicle runs (siz_t, siz_f) or \"swarm\", found \"siz_q\"");
  EXPECT_HAS(errors_of(one_vehicle({{"siz_f", {{"mean_error_m", {{"min", 2.0}, {"max", 1.0}}}}}})),
             "/expect/siz_f/mean_error_m: expected min ≤ max, found min 2 > max 1");
  EXPECT_HAS(errors_of(one_vehicle({{"swarm", {{"all_declarators", {{"runs_declared", {{"min", 1}}}}}}}})),
             "/expect/swarm: expected a scenario of two or more vehicles");
  // The schema: bounds must be numbers, one of min / max is required, judge is an enum.
  EXPECT_HAS(errors_of(one_vehicle({{"siz_f", {{"success_rate", {{"min", "high"}}}}}})),
             "/expect/siz_f/success_rate/min: expected a number");
  EXPECT_NE(errors_of(one_vehicle({{"siz_f", {{"success_rate", json::object()}}}})), "");
  EXPECT_HAS(errors_of(one_vehicle({{"siz_f", {{"success_rate", {{"min", 0.9}, {"judge", "vibes"}}}}}})),
             "/expect/siz_f/success_rate/judge: expected one of [\"value\",\"interval\"]");
  EXPECT_EQ(errors_of(one_vehicle({{"siz_f", {{"success_rate", {{"min", 0.9}, {"judge", "interval"}}}}}})), "");
}

TEST(Expectations, RoundTripAndDoNotChangeTheScenarioIdentity) {
  const Scenario s = scenario_from_json(
      one_vehicle({{"siz_t", {{"within_2m_share", {{"max", 0.25}}}}},
                   {"siz_f", {{"success_rate", {{"min", 0.96}, {"judge", "interval"}}}, {"mean_dx_m", {{"min", 0.5}, {"max", 1.05}}}}}}),
      "e.json");
  ASSERT_EQ(s.expect.size(), 3u);
  const Scenario back = scenario_from_json(scenario_to_json(s), "back");
  EXPECT_EQ(scenario_to_json(back), scenario_to_json(s));
  Scenario plain = s;
  plain.expect.clear();
  EXPECT_EQ(scenario_digest(plain), scenario_digest(s));
}

json summary_with(std::uint32_t runs, std::uint32_t success, double mean_error_m, Interval error_ci) {
  return {{"declarators",
           {{"siz_f",
             {{"runs", runs},
              {"success", success},
              {"success_rate", static_cast<double>(success) / runs},
              {"success_rate_ci95", {0.0, 1.0}},
              {"spurious", runs - success},
              {"over_time", 0},
              {"lost", 0},
              {"within_2m", success / 2},
              {"within_2m_share_ci95", {0.3, 0.7}},
              {"mean_error_m", mean_error_m},
              {"mean_error_m_ci95", {error_ci.lo, error_ci.hi}}}}}}};
}

Expectation expectation(const std::string& metric, std::optional<double> min, std::optional<double> max, Judge judge) {
  Expectation e;
  e.group = e.name = "siz_f";
  e.metric = metric;
  e.min = min;
  e.max = max;
  e.judge = judge;
  return e;
}

TEST(Expectations, ValueAndIntervalJudging) {
  const json summary = summary_with(100, 90, 1.1, {0.95, 1.25});
  const auto r = check_expectations({expectation("mean_error_m", std::nullopt, 1.0, Judge::kValue),
                                     expectation("mean_error_m", std::nullopt, 1.0, Judge::kInterval),
                                     expectation("mean_error_m", std::nullopt, 0.9, Judge::kInterval),
                                     expectation("spurious_rate", std::nullopt, 0.05, Judge::kValue),
                                     expectation("spurious_rate", std::nullopt, 0.05, Judge::kInterval),
                                     expectation("within_2m_share", 0.4, 0.6, Judge::kValue)},
                                    summary);
  ASSERT_EQ(r.size(), 6u);
  EXPECT_FALSE(r[0].passed);  // 1.1 > 1.0
  EXPECT_TRUE(r[1].passed);   // the interval reaches down to 0.95 ≤ 1.0
  EXPECT_FALSE(r[2].passed);  // even its lower bound 0.95 is above 0.9
  EXPECT_FALSE(r[3].passed);  // 10 of 100 spurious
  // Wilson interval of 10/100 is [0.055, 0.174]: significantly above 5 %.
  EXPECT_FALSE(r[4].passed);
  ASSERT_TRUE(r[4].interval);
  EXPECT_NEAR(r[4].interval->lo, 0.0552, 1e-3);
  EXPECT_TRUE(r[5].passed);  // 45 of 90
  EXPECT_DOUBLE_EQ(*r[5].value, 0.5);
  EXPECT_HAS(expectation_line(r[0]), "expect siz_f mean_error_m ≤ 1: 1.1 [0.95, 1.25] FAILED");
  EXPECT_HAS(expectation_line(r[1]), "(judged on the 95 % interval) ok");
}

TEST(Expectations, AMissingFigureFailsAndSaysWhy) {
  const auto r = check_expectations({expectation("mean_error_m", std::nullopt, 1.0, Judge::kValue)},
                                    json{{"declarators", {{"siz_t", json::object()}}}});
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].passed);
  EXPECT_HAS(r[0].detail, "no declarator \"siz_f\" in summary.json (present: siz_t)");
  json none = summary_with(10, 0, 0.0, {0, 0});
  none["declarators"]["siz_f"]["mean_error_m"] = nullptr;
  EXPECT_FALSE(check_expectations({expectation("mean_error_m", std::nullopt, 1.0, Judge::kValue)}, none)[0].passed);
}

TEST(Expectations, JunitNamesEachExpectationAndEscapes) {
  ExpectationResult ok{expectation("success_rate", 0.9, std::nullopt, Judge::kValue), true, 0.95, std::nullopt, "0.95"};
  ExpectationResult bad{expectation("mean_error_m", std::nullopt, 1.0, Judge::kValue), false, 1.5, std::nullopt,
                        "1.5 <&>"};
  const std::string x = junit_xml("my\"scen", {ok, bad});
  EXPECT_HAS(x, "<testsuites name=\"plume expectations\" tests=\"2\" failures=\"1\">");
  EXPECT_HAS(x, "<testsuite name=\"my&quot;scen\" tests=\"2\" failures=\"1\">");
  EXPECT_HAS(x, "<testcase classname=\"my&quot;scen.siz_f\" name=\"success_rate ≥ 0.9\">");
  EXPECT_HAS(x, "<failure message=\"1.5 &lt;&amp;&gt;\">");
  EXPECT_HAS(x, "(/expect/siz_f/mean_error_m)");
}

// As CI uses it: a smoke batch with one expectation that holds and one that
// cannot; plume exits 4, names the failure, writes JUnit, keeps the results;
// a resume after editing the expectations judges again without rerunning.
TEST(ExpectationsCli, FailingExpectationExitsFourWithJunitAndKeepsResults) {
  const auto dir = scratch_dir();
  json s = json::parse(slurp_file(testing::source_dir() / "scenarios" / "smoke.json"));
  s["runs"] = 2;
  s["expect"] = {{"siz_f", {{"success_rate", {{"min", 0.0}}}, {"mean_error_m", {{"max", -1.0}}}}}};
  const auto scenario = write_json(dir / "s.json", s);
  const auto out = dir / "out", junit = dir / "junit.xml";
  const auto r = plume("run " + scenario.string() + " -q --out " + out.string() + " --junit " + junit.string(), dir);
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_HAS(r.out, "expect siz_f success_rate ≥ 0: ");
  EXPECT_HAS(r.out, "expect siz_f mean_error_m ≤ -1: ");
  EXPECT_HAS(r.err, "1 of 2 expectations failed");
  EXPECT_EQ(testing::count_lines(slurp_file(out / "runs.jsonl")), 4u);  // 2 runs × 2 declarators
  const std::string x = slurp_file(junit);
  EXPECT_HAS(x, "tests=\"2\" failures=\"1\"");
  EXPECT_HAS(x, "name=\"mean_error_m ≤ -1\">\n      <failure");

  s["expect"]["siz_f"].erase("mean_error_m");
  write_json(scenario, s);
  const auto again = plume("run " + scenario.string() + " -q --out " + out.string() + " --junit " + junit.string(), dir);
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_HAS(again.out, "resumed 2 completed runs, ran 0");
  EXPECT_HAS(slurp_file(junit), "tests=\"1\" failures=\"0\"");
}

TEST(ExpectationsCli, ShardsAreJudgedAfterTheMerge) {
  const auto dir = scratch_dir();
  json s = json::parse(slurp_file(testing::source_dir() / "scenarios" / "smoke.json"));
  s["runs"] = 2;
  s["expect"] = {{"siz_t", {{"mean_error_m", {{"max", -1.0}}}}}};
  const auto scenario = write_json(dir / "s.json", s);
  EXPECT_EQ(plume("run " + scenario.string() + " -q --shard 0/2 --out " + (dir / "a").string() + " --junit " +
                      (dir / "j.xml").string(),
                  dir)
                .status,
            2);
  for (const char* i : {"0", "1"}) {
    const auto r = plume("run " + scenario.string() + " -q --shard " + i + "/2 --out " + (dir / i).string(), dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_HAS(r.out, "expectations: judged after plume merge");
  }
  const auto m = plume("merge " + (dir / "0").string() + " " + (dir / "1").string() + " --out " +
                           (dir / "m").string() + " --junit " + (dir / "m.xml").string(),
                       dir);
  EXPECT_EQ(m.status, 4) << m.err;
  EXPECT_HAS(slurp_file(dir / "m.xml"), "failures=\"1\"");
}

}  // namespace
}  // namespace plume::scenarios
