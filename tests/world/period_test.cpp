#include "world/period.h"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "world/random.h"
#include "world/run_seeds.h"

namespace plume::world {
namespace {

constexpr int kSteps = 10;

// A vehicle of a test period: its instrument, track and sample buffer.
struct TestVehicle {
  TestVehicle(std::uint64_t run_seed, const std::string& id, std::vector<Eigen::Vector2d> track)
      : instrument(InstrumentParams{}, instrument_seed_for(run_seed, id)), track_m(std::move(track)),
        samples(kSteps) {}
  PeriodVehicle part() { return {&instrument, track_m.data(), track_m.size(), samples.data()}; }

  Instrument instrument;
  std::vector<Eigen::Vector2d> track_m;
  std::vector<StepSample> samples;
};

std::vector<Eigen::Vector2d> line(double x0_m, double y_m) {
  std::vector<Eigen::Vector2d> t;
  for (int j = 0; j < kSteps; ++j) t.emplace_back(x0_m + 0.2 * j, y_m);
  return t;
}

TEST(Period, SamplesEachVehicleAtItsPointOfEachStepBeforeTheStep) {
  const std::uint64_t run_seed = 77;
  PlumeModel model(PlumeParams{}, plume_seed_for(run_seed));
  model.advance(60.0);
  PlumeModel reference = model;  // a copy advanced by hand
  TestVehicle v(run_seed, "auv1", line(PlumeParams{}.source_m.x() + 0.5, 0.0));  // just down-flow of the source
  Instrument reference_sensor(InstrumentParams{}, instrument_seed_for(run_seed, "auv1"));

  PeriodVehicle part = v.part();
  const double t0_s = model.time_s();
  advance_period(model, kSteps, &part, 1);

  EXPECT_EQ(model.step_count(), reference.step_count() + kSteps);
  double concentration_sum = 0.0;
  for (int j = 0; j < kSteps; ++j) {
    const InstrumentReading r = reference_sensor.sample(reference, v.track_m[static_cast<std::size_t>(j)]);
    const StepSample& got = v.samples[static_cast<std::size_t>(j)];
    EXPECT_EQ(got.t_s, reference.time_s());
    EXPECT_NEAR(got.t_s, t0_s + j * 0.01, 1e-9);
    EXPECT_EQ(got.reading.concentration, r.concentration);
    EXPECT_EQ(got.reading.detected, r.detected);
    EXPECT_EQ(got.reading.flow_measured_mps, r.flow_measured_mps);
    concentration_sum += got.reading.concentration;
    reference.step();
  }
  EXPECT_EQ(model.time_s(), reference.time_s());
  EXPECT_GT(concentration_sum, 0.0);  // in the plume: the comparison saw real concentrations
}

TEST(Period, ShortTrackHoldsItsLastPoint) {
  PlumeModel model(PlumeParams{}, 5);
  model.advance(60.0);
  PlumeModel reference = model;
  TestVehicle held(5, "auv1", {Eigen::Vector2d(30.0, 0.0), Eigen::Vector2d(31.0, 0.0)});
  Instrument reference_sensor(InstrumentParams{}, instrument_seed_for(5, "auv1"));
  PeriodVehicle part = held.part();
  advance_period(model, kSteps, &part, 1);
  for (int j = 0; j < kSteps; ++j) {
    const Eigen::Vector2d at = j == 0 ? Eigen::Vector2d(30.0, 0.0) : Eigen::Vector2d(31.0, 0.0);
    EXPECT_EQ(held.samples[static_cast<std::size_t>(j)].reading.concentration,
              reference_sensor.sample(reference, at).concentration);
    reference.step();
  }
  EXPECT_EQ(track_index(1, 7), 0u);
  EXPECT_EQ(track_index(10, 9), 9u);
}

TEST(Period, AVehiclesSamplesDoNotDependOnWhoElseTakesPartOrTheirOrder) {
  const std::uint64_t run_seed = 31;
  auto samples_of_auv2 = [&](const std::vector<std::string>& ids) {
    PlumeModel model(PlumeParams{}, plume_seed_for(run_seed));
    model.advance(60.0);
    std::vector<TestVehicle> fleet;
    fleet.reserve(ids.size());
    for (const auto& id : ids) fleet.emplace_back(run_seed, id, line(25.0, 2.0 * (id.back() - '1')));
    std::vector<PeriodVehicle> parts;
    for (auto& v : fleet) parts.push_back(v.part());
    for (int k = 0; k < 5; ++k) advance_period(model, kSteps, parts.data(), parts.size());
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (ids[i] == "auv2") return fleet[i].samples;
    return std::vector<StepSample>{};
  };
  const auto alone = samples_of_auv2({"auv2"});
  const auto three = samples_of_auv2({"auv1", "auv2", "auv3"});
  const auto reversed = samples_of_auv2({"auv3", "auv2", "auv1"});
  ASSERT_EQ(alone.size(), static_cast<std::size_t>(kSteps));
  for (std::size_t j = 0; j < alone.size(); ++j) {
    EXPECT_EQ(alone[j].reading.concentration, three[j].reading.concentration);
    EXPECT_EQ(alone[j].reading.flow_measured_mps, three[j].reading.flow_measured_mps);
    EXPECT_EQ(alone[j].reading.flow_measured_mps, reversed[j].reading.flow_measured_mps);
  }
}

TEST(Period, NeighboursAreTheOthersInGivenOrderAtTheirLastStepPoint) {
  TestVehicle a(1, "a", line(10.0, 0.0));
  TestVehicle b(1, "b", {Eigen::Vector2d(50.0, 5.0)});  // a one-point (held) track
  TestVehicle c(1, "c", line(70.0, -5.0));
  std::array<PeriodVehicle, 3> parts{a.part(), b.part(), c.part()};
  auto neighbours = [&](std::size_t self) {
    std::vector<Eigen::Vector2d> out;
    for_each_neighbour(parts.data(), parts.size(), self, kSteps,
                       [&](std::size_t o, std::size_t j) { out.push_back(parts[o].track_m[j]); });
    return out;
  };
  const auto of_a = neighbours(0);
  ASSERT_EQ(of_a.size(), 2u);
  EXPECT_EQ(of_a[0], Eigen::Vector2d(50.0, 5.0));
  EXPECT_EQ(of_a[1], c.track_m.back());
  const auto of_b = neighbours(1);
  ASSERT_EQ(of_b.size(), 2u);
  EXPECT_EQ(of_b[0], a.track_m.back());
  EXPECT_EQ(of_b[1], c.track_m.back());
  EXPECT_EQ(neighbours(parts.size()).size(), 3u);  // a vehicle that took no part sees all
}

TEST(MissionWindow, EndsOnePeriodAfterTMax) {
  // World time is step count × dt, as PlumeModel::time_s() gives it.
  const double dt_s = 0.01;
  const MissionWindow w{6000 * dt_s, 1000.0, 10 * dt_s};
  EXPECT_FALSE(w.over(6000 * dt_s));
  EXPECT_FALSE(w.over(106000 * dt_s));  // T_max: the agents stop themselves here
  EXPECT_FALSE(w.over(106009 * dt_s));
  EXPECT_TRUE(w.over(106010 * dt_s));  // one period past T_max, however the product rounds
  EXPECT_TRUE(w.over(106011 * dt_s));
}

TEST(RunSeeds, StreamsOfARunAreDistinctAndPinned) {
  const std::uint64_t run = run_seed_for(20080601, 3);
  EXPECT_EQ(run, derive_seed(20080601, std::uint64_t{3}));
  EXPECT_NE(run, run_seed_for(20080601, 4));
  // The label is part of every result: changing it changes every plume.
  EXPECT_EQ(kPlumeSeedLabel, "world/plume");
  EXPECT_EQ(plume_seed_for(run), derive_seed(run, "world/plume"));
  EXPECT_NE(plume_seed_for(run), instrument_seed_for(run, "auv1"));
  EXPECT_NE(instrument_seed_for(run, "auv1"), instrument_seed_for(run, "auv2"));
}

}  // namespace
}  // namespace plume::world
