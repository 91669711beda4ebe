// plan_period() and absorb() allocate nothing in steady state. Global
// operator new is replaced in this test binary to count allocations while a
// flag is set.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/vehicles/agent_driver.h"
#include "tests/vehicles/synthetic_plume.h"
#include "vehicles/siz_f.h"
#include "vehicles/siz_t.h"
#include "vehicles/swarm_siz_f.h"
#include "vehicles/swarm_siz_f_confirmed.h"
#include "vehicles/swarm_siz_f_mean_flow.h"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace plume::vehicles {
namespace {

// Flies the agent through its whole mission over a synthetic plume (10
// steps a period), counting allocations inside before_period(period),
// plan_period and absorb only. Returns the periods flown.
template <class BeforePeriod>
long fly_whole_mission(VehicleAgent& a, BeforePeriod before_period) {
  testing::SyntheticPlume plume;
  plume.detect_probability = 0.3;
  std::array<Pose, 10> poses;
  std::array<Sample, 10> samples;
  long periods = 0;
  g_allocations = 0;
  while (!a.mission_complete()) {
    g_counting = true;
    before_period(periods);
    a.plan_period(10, 0.01, poses.data());
    g_counting = false;
    for (int j = 0; j < 10; ++j) samples[j] = plume.sample(poses[j]);
    g_counting = true;
    a.absorb(samples.data(), 10);
    g_counting = false;
    a.clear_events();
    ++periods;
  }
  return periods;
}

TEST(VehicleAgentAllocation, PlanAndAbsorbAllocateNothingThroughAWholeMission) {
  MissionContext m;
  m.home_m = Eigen::Vector2d(80, -30);
  VehicleAgent a(AgentParams{}, m);
  const long periods = fly_whole_mission(a, [](long) {});
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(periods, 1000);
  EXPECT_EQ(a.declarations().size(), 2u);
}

// The same with the cooperative declarators reading a swarm queue that a
// neighbour's LCDPs join every 20 s, as the world relays them, and the
// vehicles taking turns (the neighbour, ranked first, stays near its LCDPs).
TEST(VehicleAgentAllocation, CooperativeDeclaratorsAndRelayedLcdpsAllocateNothing) {
  MissionContext m;
  m.home_m = Eigen::Vector2d(80, -30);
  m.vehicle_key = 100;
  AgentParams params;
  params.cooperation.cloverleaf_turns = true;
  AgentParts parts;
  parts.declarators.push_back(std::make_unique<SizT>(SizTParams{}));
  parts.declarators.push_back(std::make_unique<SizF>(SizFParams{}));
  parts.declarators.push_back(std::make_unique<SwarmSizF>(SwarmSizFParams{}));
  parts.declarators.push_back(std::make_unique<SwarmSizFMeanFlow>(SwarmSizFMeanFlowParams{}));
  parts.declarators.push_back(std::make_unique<SwarmSizFConfirmed>(SwarmSizFConfirmedParams{}));
  VehicleAgent a(params, m, std::move(parts));
  std::uint32_t relayed = 0;
  const Eigen::Vector2d neighbour(24.0, 12.0);
  long waiting = 0;
  const long periods = fly_whole_mission(a, [&](long period) {
    waiting += a.waiting_turn() ? 1 : 0;
    if (period % 200 == 0) a.add_swarm_lcdp({a.pose().t_s, Eigen::Vector2d(21.0 + 0.1 * relayed, 0.5), 0.1, relayed++, 1, 7});
    a.set_neighbours(&neighbour, 1);
  });
  EXPECT_GT(periods, 1000);
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(relayed, 5u);
  EXPECT_GT(waiting, 0);  // it did wait its turn
  int mean_flow = 0;
  int confirmed = 0;
  for (const Declaration& d : a.declarations()) {
    mean_flow += d.declarator == "swarm_siz_f_mean_flow";
    confirmed += d.declarator == "swarm_siz_f_confirmed";
  }
  EXPECT_EQ(mean_flow, 1);
  EXPECT_EQ(confirmed, 1);
}

}  // namespace
}  // namespace plume::vehicles
