// The world step must not touch the heap in steady state. This file replaces
// the global operator new for the whole test binary with a counting one.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "world/instrument.h"
#include "world/period.h"
#include "world/plume_model.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace plume::world {
namespace {

TEST(PlumeModel, StepAndQueriesAllocateNothingInSteadyState) {
  PlumeModel model(PlumeParams{}, 4);
  Instrument sensor(InstrumentParams{}, 5);
  model.advance(60.0);
  const long before = g_allocations.load();
  double sink = 0.0;
  for (int k = 0; k < 3000; ++k) {
    model.step();
    sink += model.concentration({40.0, 0.0}) + model.velocity({40.0, 0.0}).x();
    sink += sensor.sample(model, {45.0, 1.0}).concentration;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(model.filament_count(), 300u);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter is live: a vector does allocate.
  const long mark = g_allocations.load();
  std::vector<double> probe(10);
  EXPECT_GT(g_allocations.load(), mark);
}

TEST(Period, AdvanceAndNeighboursAllocateNothingInSteadyState) {
  constexpr int kSteps = 10;
  PlumeModel model(PlumeParams{}, 4);
  model.advance(60.0);
  std::vector<Instrument> sensors;
  std::vector<std::vector<Eigen::Vector2d>> tracks(3);
  std::vector<std::vector<StepSample>> samples(3, std::vector<StepSample>(kSteps));
  std::vector<PeriodVehicle> parts;
  for (int v = 0; v < 3; ++v) {
    sensors.emplace_back(InstrumentParams{}, 10 + v);
    for (int j = 0; j < kSteps; ++j) tracks[v].emplace_back(30.0 + 0.1 * j, -2.0 + 2.0 * v);
  }
  for (int v = 0; v < 3; ++v) parts.push_back({&sensors[v], tracks[v].data(), tracks[v].size(), samples[v].data()});
  std::vector<Eigen::Vector2d> neighbours;
  neighbours.reserve(parts.size());
  const long before = g_allocations.load();
  double sink = 0.0;
  for (int k = 0; k < 300; ++k) {
    advance_period(model, kSteps, parts.data(), parts.size(), [&](const PlumeModel& m) { sink += m.time_s(); });
    for (std::size_t self = 0; self < parts.size(); ++self) {
      neighbours.clear();
      for_each_neighbour(parts.data(), parts.size(), self, kSteps,
                         [&](std::size_t o, std::size_t j) { neighbours.push_back(parts[o].track_m[j]); });
      sink += neighbours.size() + samples[self][kSteps - 1].reading.concentration;
    }
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(model.step_count(), 6000u + 300u * kSteps);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace plume::world
