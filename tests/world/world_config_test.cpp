#include "world/world_config.h"

#include <gtest/gtest.h>

namespace plume::world {
namespace {

using nlohmann::json;

TEST(WorldConfig, PlumeParamsRoundTripThroughJson) {
  PlumeParams p;
  p.area = {-10.0, 90.0, 0.0, 120.0};
  p.source_m = {5.0, 60.0};
  p.dt_s = 0.02;
  p.flow.mean_mps = {0.0, -1.5};
  p.flow.nodes_x = 11;
  p.filaments.q_molecules = 1e9;
  p.filaments.max_filaments = 1234;
  const json j = p;
  EXPECT_EQ(j.at("source_m"), json::array({5.0, 60.0}));
  EXPECT_EQ(j.at("flow").at("mean_mps"), json::array({0.0, -1.5}));
  const PlumeParams q = j.get<PlumeParams>();
  EXPECT_EQ(json(q), j);
  EXPECT_EQ(q.area.y_max_m, 120.0);
  EXPECT_EQ(q.flow.nodes_x, 11u);
  EXPECT_EQ(q.filaments.max_filaments, 1234u);
}

TEST(WorldConfig, DepthAndDispersionModeRoundTripThroughJson) {
  PlumeParams p;
  EXPECT_EQ(json(p).at("filaments").at("dispersion"), "3d");  // Farrell et al. 2002's model is 3-D
  p.source_depth_m = 35.0;
  p.filaments.dispersion = FilamentDispersion::k2d;
  const json j = p;
  EXPECT_EQ(j.at("source_depth_m"), 35.0);
  EXPECT_EQ(j.at("filaments").at("dispersion"), "2d");
  const PlumeParams q = j.get<PlumeParams>();
  EXPECT_EQ(q.source_depth_m, 35.0);
  EXPECT_EQ(q.filaments.dispersion, FilamentDispersion::k2d);
  json bad = j;
  bad["filaments"]["dispersion"] = "3D";
  EXPECT_THROW(bad.get<PlumeParams>(), json::type_error);
}

TEST(WorldConfig, InstrumentParamsRoundTripThroughJson) {
  InstrumentParams p;
  p.threshold_per_cm3 = 250.0;
  p.flow_noise_std_mps = 0.05;
  const json j = p;
  EXPECT_EQ(j, (json{{"threshold_per_cm3", 250.0}, {"flow_noise_std_mps", 0.05}}));
  const InstrumentParams q = j.get<InstrumentParams>();
  EXPECT_EQ(q.threshold_per_cm3, 250.0);
  EXPECT_EQ(q.flow_noise_std_mps, 0.05);
}

TEST(WorldConfig, MissingKeyThrows) {
  json j = PlumeParams{};
  j.at("flow").erase("k_x_m2ps");
  EXPECT_THROW(j.get<PlumeParams>(), json::out_of_range);
}

TEST(WorldConfig, WrongTypesThrow) {
  json j = PlumeParams{};
  j["dt_s"] = "fast";
  EXPECT_THROW(j.get<PlumeParams>(), json::type_error);
  json k = PlumeParams{};
  k["source_m"] = json::array({1.0, 2.0, 3.0});
  EXPECT_THROW(k.get<PlumeParams>(), json::type_error);
  json m = PlumeParams{};
  m["flow"]["mean_mps"] = 2.0;
  EXPECT_THROW(m.get<PlumeParams>(), json::type_error);
}

}  // namespace
}  // namespace plume::world
