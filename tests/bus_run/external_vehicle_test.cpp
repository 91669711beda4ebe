// External vehicles in scenario files: what a file may say about one, what
// the scorer is told, and the buses that cannot carry one.

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/scenarios/plume_command.h"
#include "scenarios/batch_error.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/single_run.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;

std::string errors_of(const std::string& text) {
  try {
    parse_scenario(text, "ext.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

constexpr const char* kMixed = R"({"name":"mixed","vehicles":[{"id":"auv1"},
  {"id":"cv1","external":true,"declarator_names":["upflow_hit","second_guess"],"home_m":[70,20],"depth_m":4,
   "autopilot":{"speed_command_max_mps":1.2},"avoidance":{"min_separation_m":7}}]})";

TEST(ExternalVehicle, LoadsWithItsDeclaratorNamesAndAssignment) {
  const Scenario s = parse_scenario(kMixed, "mixed.json");
  ASSERT_EQ(s.vehicles.size(), 2u);
  EXPECT_FALSE(s.vehicles[0].external);
  const VehicleSpec& v = s.vehicles[1];
  EXPECT_TRUE(v.external);
  EXPECT_EQ(declarator_names(v), (std::vector<std::string>{"upflow_hit", "second_guess"}));
  EXPECT_EQ(external_vehicle_ids(s), std::vector<std::string>{"cv1"});

  // The scorer scores its own names; the world expects it and tells it its assignment.
  const RunRecorderConfig rc = recorder_config(s, 0, 1);
  ASSERT_EQ(rc.vehicles.size(), 2u);
  EXPECT_EQ(rc.vehicles[1].second, (std::vector<std::string>{"upflow_hit", "second_guess"}));
  const world::WorldServiceConfig wc = world_config(s, 0, 1);
  EXPECT_EQ(wc.expected_vehicles, 2u);
  ASSERT_EQ(wc.assignments.size(), 2u);
  const auto& a = wc.assignments[1];
  EXPECT_EQ(a.vehicle_id(), "cv1");
  EXPECT_TRUE(a.external());
  EXPECT_DOUBLE_EQ(a.home_x_m(), 70.0);
  EXPECT_DOUBLE_EQ(a.home_y_m(), 20.0);
  EXPECT_DOUBLE_EQ(a.speed_max_mps(), 1.2);
  EXPECT_DOUBLE_EQ(a.min_separation_m(), 7.0);
  ASSERT_EQ(a.declarators().size(), 2u);
  EXPECT_EQ(a.declarators()[0], "upflow_hit");
  EXPECT_FALSE(wc.assignments[0].external());
  EXPECT_EQ(wc.assignments[0].declarators().size(), 2u);  // siz_t, siz_f

  // Written back (scenario.json of a results folder) it reads the same.
  const Scenario again = scenario_from_json(scenario_to_json(s), "again.json");
  EXPECT_EQ(scenario_digest(again), scenario_digest(s));
  EXPECT_TRUE(again.vehicles[1].external);
}

TEST(ExternalVehicle, NativeScenariosKeepTheirDigest) {
  // "external": false written out would change every existing results folder's identity.
  const Scenario s = parse_scenario(R"({"name":"x","vehicles":[{"id":"auv1"}]})", "x.json");
  EXPECT_FALSE(scenario_to_json(s)["vehicles"][0].contains("external"));
  const Scenario f = parse_scenario(R"({"name":"x","vehicles":[{"id":"auv1","external":false}]})", "x.json");
  EXPECT_EQ(scenario_digest(f), scenario_digest(s));
}

TEST(ExternalVehicle, FileErrorsNameTheVehicleAndWhatWasExpected) {
  EXPECT_NE(errors_of(R"({"name":"x","vehicles":[{"id":"cv1","external":true}]})")
                .find("ext.json: /vehicles/0: expected declarator_names on an external vehicle"),
            std::string::npos);
  EXPECT_NE(errors_of(R"({"name":"x","vehicles":[{"id":"auv1","declarator_names":["mine"]}]})")
                .find("ext.json: /vehicles/0/declarator_names: expected declarator_names only on an external vehicle"),
            std::string::npos);
  EXPECT_NE(errors_of(R"({"name":"x","vehicles":[{"id":"cv1","external":true,"declarator_names":["a"],
                          "siz_f":{"epsilon_m":5}}]})")
                .find("ext.json: /vehicles/0/siz_f: expected no siz_f on an external vehicle"),
            std::string::npos);
  // The schema: names are DDS key strings, at most 8, no repeats.
  EXPECT_NE(errors_of(R"({"name":"x","vehicles":[{"id":"cv1","external":true,"declarator_names":["a b"]}]})")
                .find("/vehicles/0/declarator_names/0"),
            std::string::npos);
  EXPECT_NE(errors_of(R"({"name":"x","vehicles":[{"id":"cv1","external":true,"declarator_names":["a","a"]}]})")
                .find("/vehicles/0/declarator_names"),
            std::string::npos);
  EXPECT_NE(errors_of(R"({"name":"x","vehicles":[{"id":"cv1","external":"yes"}]})")
                .find("/vehicles/0/external"),
            std::string::npos);
}

TEST(ExternalVehicle, InProcessBusAndDirectLoopRefuseIt) {
  const Scenario s = parse_scenario(kMixed, "mixed.json");
  try {
    run_single_inprocess(s, 0, 1, {});
    ADD_FAILURE() << "the in-process bus ran an external vehicle";
  } catch (const BatchError& e) {
    EXPECT_NE(std::string(e.what()).find("/vehicles/1 (cv1) is external"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--bus dds"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run_single(s, 0, 1, {}), BatchError);
}

TEST(ExternalVehicle, PlumeValidateAcceptsItAndPlumeRunInProcessRefusesIt) {
  const fs::path dir = fs::temp_directory_path() / "plume_external_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = testing::write_json(dir / "mixed.json", nlohmann::json::parse(kMixed));
  const auto v = testing::plume("validate " + file.string(), dir);
  EXPECT_EQ(v.status, 0) << v.err;
  EXPECT_NE(v.out.find("2 vehicles"), std::string::npos) << v.out;
  const auto r = testing::plume("run " + file.string() + " --runs 1 --quiet --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("(cv1) is external"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--bus dds"), std::string::npos) << r.err;
  const auto w = testing::plume("vehicle " + file.string() + " --id cv1", dir);
  EXPECT_EQ(w.status, 2);
  EXPECT_NE(w.err.find("'cv1' is external"), std::string::npos) << w.err;
}

}  // namespace
}  // namespace plume::scenarios
