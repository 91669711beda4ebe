#include "world/instrument.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace plume::world {
namespace {

TEST(Instrument, DetectsExactlyWhenConcentrationExceedsThreshold) {
  const PlumeParams p;
  PlumeModel model(p, 2);
  model.advance(60.0);
  Instrument sensor(InstrumentParams{}, 1);
  int detections = 0;
  for (int k = 0; k < 2000; ++k) {
    model.step();
    const Eigen::Vector2d at(30.0 + 0.01 * k, 0.0);
    const InstrumentReading r = sensor.sample(model, at);
    EXPECT_EQ(r.concentration, model.concentration(at));
    EXPECT_EQ(r.detected, r.concentration > 100.0);
    detections += r.detected;
  }
  EXPECT_GT(detections, 0);
}

TEST(Instrument, ReadsThePlumeAtItsOwnDepth) {
  const PlumeParams p;
  PlumeModel model(p, 2);
  model.advance(60.0);
  Instrument at_source(InstrumentParams{}, 1);
  Instrument same(InstrumentParams{}, 1, p.source_depth_m);
  Instrument deeper(InstrumentParams{}, 1, p.source_depth_m + 0.7);
  Instrument far_below(InstrumentParams{}, 1, p.source_depth_m + 20.0);
  int detections = 0;
  // 60 s along the centreline, 22 to 40 m downstream: long enough to meet the
  // meandering plume (20 s were not, for some seeds).
  for (int k = 0; k < 6000; ++k) {
    model.step();
    const Eigen::Vector2d at(22.0 + 0.003 * k, 0.0);
    const InstrumentReading r = at_source.sample(model, at);
    EXPECT_EQ(r.concentration, model.concentration(at, p.source_depth_m));
    EXPECT_EQ(same.sample(model, at).concentration, r.concentration);
    EXPECT_EQ(deeper.sample(model, at).concentration, model.concentration(at, p.source_depth_m + 0.7));
    // Filaments stray sigma sqrt(age) < 1 m in depth here: none reaches 20 m.
    EXPECT_EQ(far_below.sample(model, at).concentration, 0.0);
    detections += r.detected;
  }
  EXPECT_GT(detections, 0);
  EXPECT_THROW(Instrument(InstrumentParams{}, 1, std::nan("")), std::invalid_argument);
}

TEST(Instrument, MeasuredFlowIsTrueFlowPlusNoiseOfConfiguredStd) {
  const PlumeParams p;
  PlumeModel model(p, 2);
  InstrumentParams ip;
  ip.flow_noise_std_mps = 0.25;
  Instrument sensor(ip, 3);
  const Eigen::Vector2d at(50.0, 10.0);
  const Eigen::Vector2d truth = model.velocity(at);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Vector2d sum_sq = Eigen::Vector2d::Zero();
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d e = sensor.sample(model, at).flow_measured_mps - truth;
    sum += e;
    sum_sq += e.cwiseProduct(e);
  }
  EXPECT_NEAR(sum.x() / n, 0.0, 0.004);  // std of the mean 8e-4
  EXPECT_NEAR(sum.y() / n, 0.0, 0.004);
  EXPECT_NEAR(std::sqrt(sum_sq.x() / n), 0.25, 0.005);
  EXPECT_NEAR(std::sqrt(sum_sq.y() / n), 0.25, 0.005);
}

TEST(Instrument, NoiseStreamsDoNotDependOnVehicleOrderOrCount) {
  const PlumeParams p;
  const std::uint64_t run_seed = derive_seed(1234, std::uint64_t{0});
  // Each vehicle keeps its own pose whatever the line-up; we record the
  // watched vehicle's full readings.
  auto pose = [](const std::string& id) { return Eigen::Vector2d(40.0, 3.0 * (id.back() - '1')); };
  auto readings = [&](const std::vector<std::string>& order, const std::string& watched) {
    PlumeModel model(p, run_seed);
    std::vector<Instrument> sensors;
    for (const auto& id : order) sensors.emplace_back(InstrumentParams{}, derive_seed(run_seed, id));
    std::vector<double> out;
    for (int k = 0; k < 200; ++k) {
      model.step();
      for (std::size_t v = 0; v < order.size(); ++v) {
        const InstrumentReading r = sensors[v].sample(model, pose(order[v]));
        if (order[v] == watched) {
          out.insert(out.end(), {r.concentration, r.flow_measured_mps.x(), r.flow_measured_mps.y()});
        }
      }
    }
    return out;
  };
  const auto alone = readings({"auv1"}, "auv1");
  EXPECT_EQ(alone, readings({"auv1", "auv2"}, "auv1"));
  EXPECT_EQ(alone, readings({"auv2", "auv3", "auv1"}, "auv1"));
  // Another vehicle's stream is a different one: same place, other noise.
  PlumeModel model(p, run_seed);
  Instrument a(InstrumentParams{}, derive_seed(run_seed, "auv1"));
  Instrument b(InstrumentParams{}, derive_seed(run_seed, "auv2"));
  EXPECT_NE(a.sample(model, {40.0, 0.0}).flow_measured_mps.x(), b.sample(model, {40.0, 0.0}).flow_measured_mps.x());
}

}  // namespace
}  // namespace plume::world
