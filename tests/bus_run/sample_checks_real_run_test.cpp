// Every sample of real runs passes world/service/sample_checks.h: the checks
// refuse what a hostile peer sends (tests/world/sample_checks_test.cpp) and
// nothing a real world, vehicle or scorer sends — one and three vehicles,
// to the end of the mission.

#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "components/inprocess_bus.h"
#include "components/topics.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_loader.h"
#include "world/service/sample_checks.h"

namespace plume::scenarios {
namespace {

namespace msg = plume_msgs::msg;
namespace topics = components::topics;
using world::SampleLimits;

struct Tap {
  std::optional<SampleLimits> limits;
  std::vector<world::KnownVehicle> known;
  std::map<std::string, std::uint32_t> asked;  // last SensorReading period per vehicle
  std::vector<std::string> refused;
  std::map<std::string, int> seen;

  void note(const char* type, const world::Reason& r) {
    ++seen[type];
    if (r && refused.size() < 20) refused.push_back(*r);
  }
};

void expect_every_sample_passes(const Scenario& s) {
  components::InProcessBus bus;
  Tap tap;
  for (const auto& v : s.vehicles) tap.known.push_back({v.id, declarator_names(v)});
  const std::string run_id = run_id_for(s, 0);
  auto info_in = bus.subscribe(topics::kRunInfo, [&](const msg::RunInfo& i) {
    tap.note("RunInfo", world::check_run_info(i, run_id));
    tap.limits = world::sample_limits(i, tap.known);
  });
  auto announce_in = bus.subscribe(topics::kVehicleAnnounce, [&](const msg::VehicleAnnounce& a) {
    if (tap.limits) tap.note("VehicleAnnounce", world::check_vehicle_announce(a, *tap.limits));
  });
  auto reading_in = bus.subscribe(topics::kSensorReading, [&](const msg::SensorReading& r) {
    tap.asked[r.vehicle_id().to_string()] = r.period();
    tap.note("SensorReading", world::check_sensor_reading(r, *tap.limits));
  });
  auto state_in = bus.subscribe(topics::kVehicleState, [&](const msg::VehicleState& v) {
    world::Reason r = world::check_vehicle_state(v, *tap.limits);
    if (!r) r = world::check_answer_period(v, tap.asked[v.vehicle_id().to_string()]);
    tap.note("VehicleState", r);
  });
  auto lcdp_in = bus.subscribe(topics::kLcdpEvent, [&](const msg::LcdpEvent& e) {
    tap.note("LcdpEvent", world::check_lcdp_event(e, *tap.limits));
  });
  auto declaration_in =
      bus.subscribe(topics::kSourceDeclaration, [&](const msg::SourceDeclaration& d) {
        tap.note("SourceDeclaration", world::check_source_declaration(d, *tap.limits));
      });
  auto status_in = bus.subscribe(topics::kRunStatus, [&](const msg::RunStatus& st) {
    if (tap.limits) tap.note("RunStatus", world::check_run_status(st, *tap.limits));
  });
  BusRunOptions o;
  const RunResult result = run_on_bus(bus, s, 0, run_seed_for(s, 0), o);
  EXPECT_TRUE(tap.refused.empty()) << tap.refused.front();
  EXPECT_EQ(tap.seen["RunInfo"], 1);
  EXPECT_GT(tap.seen["VehicleState"], 1000 * static_cast<int>(s.vehicles.size()));
  EXPECT_GT(tap.seen["SensorReading"], 1000 * static_cast<int>(s.vehicles.size()));
  EXPECT_GT(tap.seen["LcdpEvent"], 0);
  EXPECT_GT(tap.seen["SourceDeclaration"], 0);
  EXPECT_GT(tap.seen["RunStatus"], 0);
  int complete = 0;  // at least one vehicle came home, so complete answers (no poses) were checked too
  for (const auto& v : result.vehicles) complete += v.mission_complete;
  EXPECT_GT(complete, 0);
}

TEST(SampleChecksOnRealRuns, PaperVehiclePassesEveryCheck) {
  Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/paper_table1.json");
  s.mission.t_max_s = 600.0;
  expect_every_sample_passes(s);
}

TEST(SampleChecksOnRealRuns, SwarmPassesEveryCheck) {
  const Scenario s = load_scenario_file(PLUME_SOURCE_DIR "/scenarios/swarm3.json");
  expect_every_sample_passes(s);
}

}  // namespace
}  // namespace plume::scenarios
