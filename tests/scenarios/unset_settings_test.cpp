// The swarm's settings (cooperation group, avoidance coordination) reach the
// canonical scenario, and so its digest, only when set: every scenario file
// main shipped before them keeps its digest, so its results folders resume.
#include <gtest/gtest.h>

#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"
#include "test_paths.h"

namespace plume::scenarios {
namespace {

using nlohmann::json;

// The digests runs.jsonl carried for these files before the swarm settings
// existed (`plume run FILE --runs 1` with the build of main at 0698937),
// re-taken when the results revision became part of the digest (revision 3)
// and at each bump since (now revision 6):
// the swarm settings, unset, still add nothing to the canonical scenario.
TEST(SwarmSettings, ShippedScenariosKeepTheirDigest) {
  const std::pair<const char*, const char*> files[] = {
      {"scenarios/best_accuracy.json", "acb9e7d3b6255590"},
      {"scenarios/paper_table1.json", "996a6b58d49dfa63"},
      {"scenarios/smoke.json", "9bfc91c1def8a226"},
      {"scenarios/swarm3.json", "b8353371eb5afb4c"},
  };
  for (const auto& [file, digest] : files) {
    const Scenario s = load_scenario_file(testing::source_dir() / file);
    EXPECT_EQ(scenario_digest(s), digest) << file;
    for (const json& v : scenario_to_json(s)["vehicles"]) {
      EXPECT_FALSE(v.contains("cooperation")) << file;
      EXPECT_FALSE(v["avoidance"].contains("horizon_s")) << file;
    }
  }
}

json one_vehicle(const json& extra) {
  json v = {{"id", "auv1"}};
  if (extra.is_object()) v.update(extra);
  return {{"name", "x"}, {"vehicles", json::array({v})}};
}

TEST(SwarmSettings, DefaultsWrittenOutLeaveTheDigestAloneSetOnesChangeIt) {
  const Scenario plain = scenario_from_json(one_vehicle({}), "plain.json");
  const Scenario defaults = scenario_from_json(
      one_vehicle({{"cooperation",
                    {{"declaration_ends_search", false}, {"cloverleaf_away_from_neighbours", false},
                     {"cloverleaf_turns", false}, {"turns_after_cooperative_declaration", false},
                     {"turn_zone_m", 20.0}, {"turn_station_m", 30.0}, {"turn_claim_age_s", 120.0},
                     {"turn_wait_max_s", 1000.0}}},
                   {"avoidance", {{"horizon_s", 0}, {"yield_to_upflow", false}, {"stand_on_distance_m", 8.0}}}}),
      "defaults.json");
  EXPECT_EQ(scenario_digest(defaults), scenario_digest(plain));

  const Scenario set = scenario_from_json(
      one_vehicle({{"cooperation", {{"declaration_ends_search", true}}}, {"avoidance", {{"horizon_s", 12.0}}}}),
      "set.json");
  EXPECT_NE(scenario_digest(set), scenario_digest(plain));
  const json v = scenario_to_json(set)["vehicles"][0];
  EXPECT_EQ(v["cooperation"], json({{"declaration_ends_search", true}}));  // the unset one stays out
  EXPECT_EQ(v["avoidance"]["horizon_s"], 12.0);
  EXPECT_FALSE(v["avoidance"].contains("yield_to_upflow"));
  // Written back (a results folder's scenario.json) it reads the same.
  const Scenario again = scenario_from_json(scenario_to_json(set), "again.json");
  EXPECT_EQ(scenario_digest(again), scenario_digest(set));
  EXPECT_TRUE(again.vehicles[0].agent.cooperation.declaration_ends_search);
  EXPECT_DOUBLE_EQ(again.vehicles[0].agent.avoidance.horizon_s, 12.0);
}

TEST(SwarmSettings, TheCooperativeDeclaratorIsNamedInTheDeclaratorsList) {
  const Scenario s = load_scenario_file(testing::source_dir() / "scenarios/swarm3_coop.json");
  for (const VehicleSpec& v : s.vehicles) {
    EXPECT_EQ(declarator_names(v), (std::vector<std::string>{"siz_t", "siz_f", "swarm_siz_f_mean_flow"})) << v.id;
    EXPECT_EQ(v.declarators[2].params.at("epsilon_m"), 7.0) << v.id;
    EXPECT_EQ(declarator_labels(v)[2].second, "over the swarm's LCDPs along their mean flow, ε_F = 7 m, N_min = 4");
  }
  // Its params are siz_f's, with siz_f's bounds; the old group is gone.
  try {
    scenario_from_json(one_vehicle({{"declarators", json::parse(R"([{"name": "swarm_siz_f", "params": {"n_min": -1}}])")}}),
                       "bad.json");
    ADD_FAILURE() << "n_min -1 accepted";
  } catch (const ScenarioError& e) {
    EXPECT_HAS(std::string(e.what()), "bad.json: /vehicles/0/declarators/0/params/n_min");
  }
  EXPECT_THROW(scenario_from_json(one_vehicle({{"cooperation", {{"siz_f", {{"enabled", true}}}}}}), "old.json"),
               ScenarioError);
}

}  // namespace
}  // namespace plume::scenarios
