// The mission figure draws the plume in the horizontal slice the vehicle
// samples, not every filament of the 3-D plume.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/report/mission_replay.h"
#include "world/plume_model.h"

namespace plume::scenarios::report {
namespace {

world::PlumeModel plume_after_s(double t_s) {
  world::PlumeModel plume(world::PlumeParams{}, 20080601);
  const auto steps = static_cast<int>(std::lround(t_s / world::PlumeParams{}.dt_s));
  for (int i = 0; i < steps; ++i) plume.step();
  return plume;
}

TEST(PlumeSlice, DrawsOnlyFilamentsNearTheSliceDepth) {
  const world::PlumeModel plume = plume_after_s(60.0);
  const double source_depth_m = world::PlumeParams{}.source_depth_m;
  const PlumeSnapshot at_source = snapshot_of(plume, 0.0, 100.0, source_depth_m);
  EXPECT_DOUBLE_EQ(at_source.depth_m, source_depth_m);
  ASSERT_GT(at_source.filaments.size(), 20u);
  EXPECT_LT(at_source.filaments.size(), plume.filaments().count);  // the 3-D plume spreads in depth
  // Every drawn filament is within three radii of the slice.
  const world::FilamentView f = plume.filaments();
  for (const FilamentDot& d : at_source.filaments) {
    bool found = false;
    for (std::size_t i = 0; i < f.count && !found; ++i) {
      found = f.x_m[i] == d.p_m.x() && f.y_m[i] == d.p_m.y() &&
              std::fabs(f.depth_m[i] - source_depth_m) <= kSliceHalfWidthRadii * std::sqrt(f.r_sq_m2[i]);
    }
    EXPECT_TRUE(found) << d.p_m.transpose();
  }
  // Another slice draws other filaments.
  const PlumeSnapshot below = snapshot_of(plume, 0.0, 100.0, source_depth_m + 2.0);
  EXPECT_NE(below.filaments.size(), at_source.filaments.size());
  // Far below the plume nothing is drawn.
  EXPECT_TRUE(snapshot_of(plume, 0.0, 100.0, source_depth_m + 50.0).filaments.empty());
}

}  // namespace
}  // namespace plume::scenarios::report
