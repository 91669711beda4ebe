// A foreign vehicle — its own process, built on the generated types and raw
// Fast DDS only (idl/examples/foreign_vehicle.cpp) — joins a run beside a
// native vehicle and is scored like it.

#include <gtest/gtest.h>

#include <chrono>

#include "components/dds/dds_bus.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"
#include "tests/components/child_process.h"

namespace plume::scenarios {
namespace {

using namespace std::chrono_literals;

TEST(ForeignVehicle, JoinsARunBesideANativeVehicleAndIsScored) {
  Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/paper_table1.json");
  s.mission.t_max_s = 400.0;
  s.mission.spin_up_s = 30.0;
  // The example's strategy is a toy (after 40 detections it declares the
  // most up-flow one); the flat plume gives it those within 400 s, which is
  // what this test needs to see it scored.
  s.world.filaments.dispersion = world::FilamentDispersion::k2d;
  const std::uint32_t run = 0;
  const auto seed = run_seed_for(s, run);

  components::DdsBusOptions o;
  o.domain_id = components::testing::test_domain_id(61);
  components::DdsBus bus(o);

  world::WorldServiceConfig wc = world_config(s, run, seed);
  wc.expected_vehicles = 2;  // auv1 (native, here) and fv1 (foreign, its own process)
  wc.vehicle_ids.push_back("fv1");  // declared external: the world refuses ids it was not given
  world::WorldService world(bus, wc);
  RunRecorderConfig rc = recorder_config(s, run, seed);
  rc.vehicles.emplace_back("fv1", std::vector<std::string>{"upflow_hit"});
  RunRecorder recorder(bus, rc);
  vehicles::VehicleComponent native(bus, vehicle_config(s, run, s.vehicles.front()));
  components::ChildProcess foreign({PLUME_FOREIGN_VEHICLE, std::to_string(o.domain_id), "fv1", wc.run_id, "80", "30"});

  ASSERT_TRUE(components::spin_until_finished(bus, {&world, &recorder, &native}, {&world, &recorder},
                                              components::Component::Clock::now() + 120s));
  EXPECT_EQ(foreign.wait(), 0);

  const RunResult r = recorder.result();
  ASSERT_EQ(r.vehicles.size(), 2u);
  const auto& fv = r.vehicles[1];
  EXPECT_EQ(fv.id, "fv1");
  EXPECT_FALSE(fv.lost);
  EXPECT_GT(fv.end_t_s, 10.0);  // it flew: its poses reached the scorer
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

}  // namespace
}  // namespace plume::scenarios
