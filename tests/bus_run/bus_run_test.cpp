// The components on a bus give exactly the results of the direct loop on the
// pure cores (scenarios/single_run.cpp): the bus path is real, and it adds
// nothing and loses nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "components/dds/dds_bus.h"
#include "components/inprocess_bus.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/single_run.h"
#include "tests/bus_run/expect_same_run.h"
#include "tests/components/child_process.h"

namespace plume::scenarios {
namespace {

Scenario short_scenario() {
  Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/paper_table1.json");
  s.mission.t_max_s = 120.0;
  s.mission.spin_up_s = 20.0;
  return s;
}

TEST(BusRun, InProcessBusEqualsDirectLoop) {
  const Scenario s = short_scenario();
  RunOptions o;
  o.record_trace = true;
  for (std::uint32_t i = 0; i < 3; ++i) {
    const auto seed = run_seed_for(s, i);
    const RunResult direct = run_single(s, i, seed, o);
    const RunResult bus = run_single_inprocess(s, i, seed, o);
    ASSERT_FALSE(direct.vehicles.empty());
    EXPECT_GT(direct.vehicles[0].trace.size(), 1000u);
    SCOPED_TRACE("run " + std::to_string(i));
    testing::expect_same_run(direct, bus);
  }
}

TEST(BusRun, VehicleDepthReachesTheInstrumentOnTheBusAndInTheDirectLoop) {
  RunOptions o;
  o.record_trace = true;
  const Scenario at_source = short_scenario();
  const auto seed = run_seed_for(at_source, 0);
  const RunResult shallow = run_single_inprocess(at_source, 0, seed, o);
  double most = 0.0;
  for (const auto& p : shallow.vehicles.at(0).trace) most = std::max(most, p.concentration);
  EXPECT_GT(most, 100.0);  // at the source depth the vehicle meets the plume
  Scenario deep = at_source;
  // Filaments stray sigma sqrt(age) <= 0.2 * sqrt(60) = 1.5 m in depth: none
  // comes near 40 m below the source.
  deep.vehicles.at(0).depth_m = deep.world.source_depth_m + 40.0;
  const RunResult direct = run_single(deep, 0, seed, o);
  const RunResult bus = run_single_inprocess(deep, 0, seed, o);
  testing::expect_same_run(direct, bus);
  ASSERT_GT(bus.vehicles.at(0).trace.size(), 1000u);
  for (const auto& p : bus.vehicles.at(0).trace) ASSERT_EQ(p.concentration, 0.0) << "t " << p.t_s;
}

TEST(BusRun, SwarmOnTheInProcessBusEqualsDirectLoopWithNeighbours) {
  Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/swarm3_coop.json");  // relays LCDPs too
  s.mission.t_max_s = 150.0;
  s.mission.spin_up_s = 20.0;
  RunOptions o;
  o.record_trace = true;
  for (std::uint32_t i = 0; i < 2; ++i) {
    const auto seed = run_seed_for(s, i);
    SCOPED_TRACE("run " + std::to_string(i));
    testing::expect_same_run(run_single(s, i, seed, o), run_single_inprocess(s, i, seed, o));
  }
}

// Taking turns (cooperation.cloverleaf_turns) ranks vehicles by the key the
// vehicle component derives from its id, as the direct loop does: the same
// runs on both, and different from the runs without turns (they acted).
TEST(BusRun, SwarmTakingTurnsOnTheInProcessBusEqualsDirectLoop) {
  Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/swarm3_coop_own.json");
  s.mission.t_max_s = 300.0;
  s.mission.spin_up_s = 20.0;
  Scenario without = s;
  for (VehicleSpec& v : s.vehicles) v.agent.cooperation.turns_after_cooperative_declaration = false;
  for (VehicleSpec& v : without.vehicles) v.agent.cooperation.cloverleaf_turns = false;
  const auto seed = run_seed_for(s, 0);
  const RunResult direct = run_single(s, 0, seed, {});
  testing::expect_same_run(direct, run_single_inprocess(s, 0, seed, {}));
  EXPECT_FALSE(direct == run_single(without, 0, seed, {}));
}

TEST(BusRun, FastDdsBusInOneProcessEqualsInProcessBus) {
  const Scenario s = short_scenario();
  RunOptions o;
  o.record_trace = true;
  const auto seed = run_seed_for(s, 0);
  const RunResult local = run_single_inprocess(s, 0, seed, o);
  components::DdsBusOptions d;
  d.domain_id = components::testing::test_domain_id(41);
  components::DdsBus bus(d);
  BusRunOptions bo;
  bo.run = o;
  const RunResult dds = run_on_bus(bus, s, 0, seed, bo);
  testing::expect_same_run(local, dds);
}

}  // namespace
}  // namespace plume::scenarios
