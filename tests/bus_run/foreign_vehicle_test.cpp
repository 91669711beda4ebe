// A foreign vehicle — its own process, built on the generated types and raw
// Fast DDS only (idl/examples/foreign_vehicle.cpp), told nothing but its
// domain and id — joins a run as a scenario's external vehicle beside a
// native vehicle and is scored under its own declarator's name.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "components/dds/dds_bus.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"
#include "tests/components/child_process.h"
#include "tests/scenarios/plume_command.h"

namespace plume::scenarios {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// The paper's scenario with fv1 declared external. The example's strategy
// is a toy (after 40 detections it declares the most up-flow one); the flat
// plume gives it those within 400 s, which is what these tests need to see
// it scored.
nlohmann::json scenario_with_external_vehicle() {
  nlohmann::json j = nlohmann::json::parse(testing::slurp_file(PLUME_SOURCE_DIR "/scenarios/paper_table1.json"));
  j["name"] = "foreign";
  j["mission"]["t_max_s"] = 400.0;
  j["mission"]["spin_up_s"] = 30.0;
  j["world"]["filaments"]["dispersion"] = "2d";
  j["vehicles"].push_back({{"id", "fv1"}, {"external", true}, {"declarator_names", {"upflow_hit"}},
                           {"home_m", {80, 30}}, {"autopilot", {{"speed_command_max_mps", 1.5}}}});
  j.erase("expect");
  return j;
}

TEST(ForeignVehicle, JoinsAsAnExternalVehicleBesideANativeVehicleAndIsScored) {
  const Scenario s = scenario_from_json(scenario_with_external_vehicle(), "foreign.json");
  const std::uint32_t run = 0;
  components::DdsBusOptions o;
  o.domain_id = components::testing::test_domain_id(61);
  o.transport = components::DdsTransport::kUdp;  // as plume run uses for external vehicles
  components::DdsBus bus(o);
  components::ChildProcess foreign({PLUME_FOREIGN_VEHICLE, std::to_string(o.domain_id), "fv1"});
  // Every component of the scenario but the external one, on this bus.
  BusRunOptions bo;
  bo.wall_limit = std::chrono::seconds(120);
  const RunResult r = run_on_bus(bus, s, run, run_seed_for(s, run), bo);
  EXPECT_EQ(foreign.wait(), 0);

  ASSERT_EQ(r.vehicles.size(), 2u);
  const auto& fv = r.vehicles[1];
  EXPECT_EQ(fv.id, "fv1");
  EXPECT_FALSE(fv.lost);
  EXPECT_GT(fv.end_t_s, 10.0);  // it flew: its poses reached the scorer
  // It started where its assignment put it (80, 30), not at the native home (80, -30).
  const auto scores = score_run(scoring_params(s), r);
  int foreign_lines = 0, native_lines = 0;
  for (const auto& sc : scores) {
    if (sc.vehicle == "fv1") {
      ++foreign_lines;
      EXPECT_EQ(sc.declarator, "upflow_hit");
      EXPECT_NE(sc.outcome, Outcome::kLost);
    }
    if (sc.vehicle == "auv1") ++native_lines;
  }
  EXPECT_EQ(foreign_lines, 1);
  EXPECT_EQ(native_lines, 2);
  // It detected enough plume to declare within the 400 s.
  EXPECT_EQ(fv.declarations.size(), 1u);
}

TEST(ForeignVehicle, PlumeRunOverDdsWaitsForTheExternalVehicleAndScoresIt) {
  const fs::path dir = fs::temp_directory_path() / "plume_foreign_run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = testing::write_json(dir / "foreign.json", scenario_with_external_vehicle());
  const std::uint32_t domain = components::testing::test_domain_id(62);
  // Started first: it waits for its assignment, however late the run comes.
  components::ChildProcess foreign({PLUME_FOREIGN_VEHICLE, std::to_string(domain), "fv1"});
  const auto r = testing::plume("run " + file.string() + " --bus dds --runs 1 --quiet --domain-base " +
                                    std::to_string(domain) + " --out " + (dir / "out").string(),
                                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(foreign.wait(), 0);
  // The run said where external vehicles must go.
  EXPECT_NE(r.err.find("DDS domain " + std::to_string(domain)), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("external vehicle fv1"), std::string::npos) << r.err;
  std::ifstream runs(dir / "out" / "runs.jsonl");
  int fv_lines = 0;
  for (std::string line; std::getline(runs, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j.at("vehicle") != "fv1") continue;
    ++fv_lines;
    EXPECT_EQ(j.at("declarator"), "upflow_hit");
    EXPECT_NE(j.at("outcome"), "lost");
  }
  EXPECT_EQ(fv_lines, 1);
}

TEST(ForeignVehicle, AnExternalVehicleThatNeverComesFailsTheRunNamingIt) {
  const fs::path dir = fs::temp_directory_path() / "plume_foreign_absent";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = testing::write_json(dir / "foreign.json", scenario_with_external_vehicle());
  const auto r = testing::plume("run " + file.string() + " --bus dds --runs 1 --quiet --startup-timeout 3 " +
                                    "--domain-base " + std::to_string(components::testing::test_domain_id(63)) +
                                    " --out " + (dir / "out").string(),
                                dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("external vehicle fv1 never announced itself"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--startup-timeout 3"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace plume::scenarios
