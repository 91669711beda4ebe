#include "scenarios/scenario_loader.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_paths.h"
#include "vehicles/vehicle_config.h"
#include "world/world_config.h"

namespace plume::scenarios {
namespace {

using nlohmann::json;

// The messages of the ScenarioError that parsing `text` throws, joined.
std::string errors_of(const std::string& text, const std::string& source = "bad.json") {
  try {
    parse_scenario(text, source);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

TEST(ScenarioLoader, MinimalFileGetsEveryDefault) {
  const Scenario s = parse_scenario(R"({"name":"x","vehicles":[{"id":"auv1"}]})", "min.json");
  EXPECT_EQ(s.name, "x");
  ASSERT_EQ(s.vehicles.size(), 1u);
  EXPECT_EQ(s.vehicles[0].id, "auv1");
  EXPECT_EQ(s.vehicles[0].home_m, Eigen::Vector2d(80.0, -30.0));
  EXPECT_EQ(s.runs, 1000u);
  EXPECT_DOUBLE_EQ(s.mission.t_max_s, 1000.0);
  EXPECT_DOUBLE_EQ(s.mission.spin_up_s, 60.0);
  EXPECT_DOUBLE_EQ(s.mission.control_period_s, 0.1);
  EXPECT_EQ(steps_per_period(s), 10);
}

// The schema's defaults and the C++ defaults must not drift: an all-defaults
// scenario must give exactly the default-constructed structs.
TEST(ScenarioLoader, AllDefaultsScenarioEqualsCppDefaults) {
  const Scenario s = parse_scenario(R"({"name":"x","vehicles":[{"id":"auv1"}]})", "min.json");
  const Scenario d;
  const VehicleSpec dv;
  EXPECT_EQ(json(s.world), json(d.world));
  EXPECT_EQ(json(s.instruments), json(d.instruments));
  EXPECT_EQ(json(s.vehicles[0].agent), json(dv.agent));
  EXPECT_EQ(s.vehicles[0].home_m, dv.home_m);
  EXPECT_EQ(s.mission.t_max_s, d.mission.t_max_s);
  EXPECT_EQ(s.mission.spin_up_s, d.mission.spin_up_s);
  EXPECT_EQ(s.mission.control_period_s, d.mission.control_period_s);
  EXPECT_EQ(s.runs, d.runs);
  EXPECT_EQ(s.master_seed, d.master_seed);
}

// ...and every key the configs write is in the schema (else a new parameter
// could never be set from a file), with the schema's default equal to C++'s.
void expect_schema_matches(const json& cpp, const std::string& pointer) {
  const json* node = scenario_schema().node_at(pointer);
  ASSERT_NE(node, nullptr) << "schema lacks " << pointer;
  if (cpp.is_object()) {
    for (const auto& [k, v] : cpp.items()) expect_schema_matches(v, pointer + "/" + k);
    EXPECT_EQ(node->at("properties").size(), cpp.size()) << "schema has extra keys at " << pointer;
    EXPECT_EQ(node->value("additionalProperties", true), false) << pointer;
  } else {
    ASSERT_TRUE(node->contains("default")) << pointer;
    EXPECT_EQ(node->at("default"), cpp) << pointer;
    EXPECT_TRUE(node->contains("title") && node->contains("description")) << pointer;
  }
}

TEST(ScenarioSchema, EveryConfigKeyIsDescribedWithTheCppDefault) {
  expect_schema_matches(json(world::PlumeParams{}), "/world");
  expect_schema_matches(json(world::InstrumentParams{}), "/instruments");
  json agent = json(vehicles::AgentParams{});
  agent["home_m"] = VehicleSpec{}.home_m;
  for (const auto& [k, v] : agent.items()) expect_schema_matches(v, "/vehicles/0/" + k);
}

TEST(ScenarioLoader, RoundTripsThroughJson) {
  const Scenario s = parse_scenario(R"({"name":"x","vehicles":[{"id":"a","siz_t":{"epsilon_m":4.5}},{"id":"b"}],
                                        "runs":7,"master_seed":9223372036854775807})", "rt.json");
  const Scenario back = scenario_from_json(scenario_to_json(s), "back");
  EXPECT_EQ(scenario_to_json(back), scenario_to_json(s));
  EXPECT_EQ(back.master_seed, 9223372036854775807ULL);
  EXPECT_DOUBLE_EQ(back.vehicles[0].agent.siz_t.epsilon_m, 4.5);
}

TEST(ScenarioLoader, UnknownKeyNamesPathAndSuggestsTheNearestName) {
  const std::string e = errors_of(R"({"name":"x","vehicles":[{"id":"a","siz_f":{"epsilon":6}}]})");
  EXPECT_HAS(e, "bad.json: /vehicles/0/siz_f/epsilon: unknown key \"epsilon\"; did you mean \"epsilon_m\"?");
  const std::string top = errors_of(R"({"name":"x","vehicles":[{"id":"a"}],"runz":3})");
  EXPECT_HAS(top, "/runz: unknown key \"runz\"; did you mean \"runs\"?");
  const std::string far = errors_of(R"({"name":"x","vehicles":[{"id":"a"}],"mission":{"zzzzzzzz":1}})");
  EXPECT_HAS(far, "allowed here: control_period_s, spin_up_s, t_max_s");
}

TEST(ScenarioLoader, WrongTypeSaysWhatWasExpectedAndFound) {
  const std::string e = errors_of(R"({"name":"x","vehicles":[{"id":"a","siz_f":{"n_min":"six"}}]})");
  EXPECT_HAS(e, "bad.json: /vehicles/0/siz_f/n_min: expected an integer (N_min), found \"six\"");
  const std::string v = errors_of(R"({"name":"x","vehicles":[{"id":"a","home_m":[80]}]})");
  EXPECT_HAS(v, "/vehicles/0/home_m: expected an array of 2 items");
  EXPECT_HAS(v, "found 1 items");
  const std::string s = errors_of(R"({"name":"x","vehicles":{"id":"a"}})");
  EXPECT_HAS(s, "/vehicles: expected an array");
}

TEST(ScenarioLoader, OutOfRangeGivesTheBoundsAndUnits) {
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[{"id":"a"}],"master_seed":-1})"),
             "/master_seed: expected an integer in [0, 9223372036854775807] (Master seed), found -1");
  const std::string e = errors_of(R"({"name":"x","vehicles":[{"id":"a","siz_f":{"epsilon_m":-3}}]})");
  EXPECT_HAS(e, "/vehicles/0/siz_f/epsilon_m: expected a number in (0, 100] (Zone radius epsilon_F, m), found -3");
  const std::string r = errors_of(R"({"name":"x","vehicles":[{"id":"a"}],"runs":0})");
  EXPECT_HAS(r, "/runs: expected an integer in [1, 10000000] (Runs), found 0");
}

TEST(ScenarioLoader, VehicleDepthIsOptionalBoundedAndRoundTrips) {
  const Scenario s = parse_scenario(
      R"({"name":"x","world":{"source_depth_m":12},"vehicles":[{"id":"a","depth_m":14.5},{"id":"b"}]})", "d.json");
  EXPECT_EQ(s.world.source_depth_m, 12.0);
  EXPECT_EQ(s.vehicles[0].depth_m, std::optional<double>(14.5));
  EXPECT_FALSE(s.vehicles[1].depth_m.has_value());  // the instrument then samples at the source depth
  const Scenario back = scenario_from_json(scenario_to_json(s), "back");
  EXPECT_EQ(back.vehicles[0].depth_m, std::optional<double>(14.5));
  EXPECT_FALSE(back.vehicles[1].depth_m.has_value());
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[{"id":"a","depth_m":-1}]})"), "bad.json: /vehicles/0/depth_m: ");
  EXPECT_HAS(errors_of(R"({"name":"x","world":{"source_depth_m":"deep"},"vehicles":[{"id":"a"}]})"),
             "bad.json: /world/source_depth_m: ");
  EXPECT_HAS(errors_of(R"({"name":"x","world":{"filaments":{"dispersion":"4d"}},"vehicles":[{"id":"a"}]})"),
             "bad.json: /world/filaments/dispersion: ");
}

TEST(ScenarioLoader, MissingRequiredKeysAndBadIdsAreNamed) {
  EXPECT_HAS(errors_of(R"({"vehicles":[{"id":"a"}]})"), "bad.json: /: missing required key \"name\"");
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[{}]})"), "/vehicles/0: missing required key \"id\"");
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[]})"), "/vehicles: expected an array of 1 to 64 items");
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[{"id":"a"},{"id":"a"}]})"),
             "/vehicles/1/id: expected a unique vehicle id, found \"a\" again");
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[{"id":"a/b"}]})"), "/vehicles/0/id: expected a string matching");
}

TEST(ScenarioLoader, ChecksWhatTheSchemaCannot) {
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[{"id":"a","home_m":[120,0]}]})"),
             "/vehicles/0/home_m: expected a point inside the area, found [120,0]");
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[{"id":"a"}],"mission":{"control_period_s":0.015}})"),
             "/mission/control_period_s: expected a whole number (1 to 1000) of world steps");
  EXPECT_HAS(errors_of(R"({"name":"x","vehicles":[{"id":"a","siz_t":{"enabled":false},"siz_f":{"enabled":false}}]})"),
             "/vehicles/0: expected at least one enabled declarator");
  EXPECT_HAS(errors_of(R"({"name":"x","world":{"area":{"x_min_m":50,"x_max_m":10}},"vehicles":[{"id":"a"}]})"),
             "/world/area/x_max_m: expected x_max_m > x_min_m");
}

TEST(ScenarioLoader, NonFiniteNumbersAreRejected) {
  EXPECT_HAS(errors_of("{\"name\":\"x\",\n\"runs\": 1e400}"), "bad.json:2:9: expected a finite number, found 1e400");
  EXPECT_HAS(errors_of(R"({"name":"x","mission":{"t_max_s":NaN}})"), "bad.json:1:34: invalid JSON");
  json doc = json::parse(R"({"name":"x","vehicles":[{"id":"a"}]})");
  doc["mission"]["t_max_s"] = std::numeric_limits<double>::infinity();
  try {
    scenario_from_json(doc, "built");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_HAS(std::string(e.what()), "built: /mission/t_max_s: expected a finite number, found inf");
  }
}

TEST(ScenarioLoader, InvalidJsonGivesFileLineColumn) {
  EXPECT_HAS(errors_of("{\n  \"name\": \"x\",\n  \"runs\": 3,\n}"), "bad.json:4:1: invalid JSON: syntax error");
  EXPECT_HAS(errors_of("[1, 2]"), "bad.json: /: expected an object (a scenario), found [1,2]");
}

TEST(ScenarioLoader, MissingFileIsNamed) {
  try {
    load_scenario_file("/nonexistent/dir/scenario.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/scenario.json: no such file");
  }
}

TEST(ScenarioLoader, ReportsEveryProblemAtOnce) {
  try {
    parse_scenario(R"({"name":"x","vehicles":[{"id":"a","siz_f":{"epsilon_m":-1,"n_min":-2}}],"runs":-5})", "f.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.messages().size(), 3u) << e.what();
  }
}

TEST(ScenarioFiles, ShippedScenariosValidate) {
  for (const char* name : {"paper_table1.json", "best_accuracy.json", "smoke.json", "swarm3.json", "swarm3_coop.json",
                           "swarm3_coop_own.json"}) {
    EXPECT_NO_THROW(load_scenario_file(testing::source_dir() / "scenarios" / name)) << name;
  }
}

TEST(ScenarioFiles, PaperTable1HoldsThePapersSetup) {
  const Scenario s = load_scenario_file(testing::source_dir() / "scenarios" / "paper_table1.json");
  EXPECT_EQ(s.runs, 1000u);
  EXPECT_DOUBLE_EQ(s.world.area.x_min_m, 0.0);
  EXPECT_DOUBLE_EQ(s.world.area.x_max_m, 100.0);
  EXPECT_DOUBLE_EQ(s.world.area.y_min_m, -50.0);
  EXPECT_DOUBLE_EQ(s.world.area.y_max_m, 50.0);
  EXPECT_EQ(s.world.source_m, Eigen::Vector2d(20.0, 0.0));
  EXPECT_DOUBLE_EQ(s.world.filaments.release_rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(s.world.dt_s, 0.01);
  EXPECT_DOUBLE_EQ(s.world.flow.mean_mps.norm(), 2.0);
  ASSERT_EQ(s.vehicles.size(), 1u);
  const auto& a = s.vehicles[0].agent;
  EXPECT_EQ(s.vehicles[0].home_m, Eigen::Vector2d(80.0, -30.0));
  EXPECT_DOUBLE_EQ(s.mission.t_max_s, 1000.0);
  EXPECT_LE(a.autopilot.speed_command_max_mps, 2.0);
  EXPECT_TRUE(a.siz_t.enabled && a.siz_f.enabled);
  EXPECT_DOUBLE_EQ(a.siz_t.epsilon_m, 6.0);
  EXPECT_EQ(a.siz_t.lcdp_count, 6);
  EXPECT_DOUBLE_EQ(a.siz_f.epsilon_m, 6.0);
  EXPECT_EQ(a.siz_f.n_min, 6);
  // The paper's mechanism: eqs. (1)-(2) steer by the measured flow.
  EXPECT_DOUBLE_EQ(a.flow_filter_time_constant_s, 0.0);
}

TEST(ScenarioFiles, BestAccuracyRunsOnThePapersWorldWithThePapersDeclarators) {
  const Scenario p = load_scenario_file(testing::source_dir() / "scenarios" / "paper_table1.json");
  const Scenario b = load_scenario_file(testing::source_dir() / "scenarios" / "best_accuracy.json");
  EXPECT_EQ(nlohmann::json(b.world), nlohmann::json(p.world));
  EXPECT_EQ(nlohmann::json(b.instruments), nlohmann::json(p.instruments));
  EXPECT_EQ(b.mission.t_max_s, p.mission.t_max_s);
  EXPECT_EQ(b.mission.spin_up_s, p.mission.spin_up_s);
  EXPECT_EQ(b.mission.control_period_s, p.mission.control_period_s);
  EXPECT_EQ(b.master_seed, p.master_seed);
  ASSERT_EQ(b.vehicles.size(), 1u);
  EXPECT_EQ(b.vehicles[0].home_m, p.vehicles[0].home_m);
  const auto& a = b.vehicles[0].agent;
  const auto& q = p.vehicles[0].agent;
  EXPECT_EQ(nlohmann::json(a.siz_t), nlohmann::json(q.siz_t));
  EXPECT_EQ(nlohmann::json(a.siz_f), nlohmann::json(q.siz_f));
  EXPECT_EQ(nlohmann::json(a.dynamics), nlohmann::json(q.dynamics));
  EXPECT_EQ(nlohmann::json(a.autopilot), nlohmann::json(q.autopilot));
}

TEST(DidYouMean, EditDistanceAndThreshold) {
  EXPECT_EQ(edit_distance("epsilon", "epsilon_m"), 2u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(closest_name("spin_up", {"t_max_s", "spin_up_s"}), "spin_up_s");
  EXPECT_FALSE(closest_name("qqqq", {"t_max_s", "spin_up_s"}));
}

}  // namespace
}  // namespace plume::scenarios
