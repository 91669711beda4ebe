#include "world/plume_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "world/plume_statistics.h"

namespace plume::world {
namespace {

// Plume statistics in the frame of the mean flow: `along` downstream of the
// source, `across` to the left of the mean-flow direction.
struct PlumeFrame {
  Eigen::Vector2d source;
  Eigen::Vector2d along;
  Eigen::Vector2d across;
  Eigen::Vector2d at(double downstream_m, double cross_m) const {
    return source + downstream_m * along + cross_m * across;
  }
};

PlumeFrame frame_of(const PlumeParams& p) {
  const Eigen::Vector2d along = p.flow.mean_mps.normalized();
  return {p.source_m, along, Eigen::Vector2d(-along.y(), along.x())};
}

// The paper profile turned by `quarter_turns` x 90 degrees about the origin:
// area, source and mean flow all rotate, nothing else changes.
PlumeParams rotated_profile(int quarter_turns) {
  PlumeParams p;
  for (int k = 0; k < quarter_turns; ++k) {
    const Area a = p.area;
    p.area = {-a.y_max_m, -a.y_min_m, a.x_min_m, a.x_max_m};
    p.source_m = Eigen::Vector2d(-p.source_m.y(), p.source_m.x());
    p.flow.mean_mps = Eigen::Vector2d(-p.flow.mean_mps.y(), p.flow.mean_mps.x());
  }
  return p;
}

struct Profile {
  double centroid_m = 0.0;
  double width_m = 0.0;  // std of the time-mean concentration across the flow
  double mean_count = 0.0;
};

// Time-mean concentration across the plume at `downstream_m`, sampled every
// 0.1 s over `horizon_s` after a 60 s spin-up, points every 2 m.
Profile mean_profile(const PlumeParams& p, std::uint64_t seed, double downstream_m, double horizon_s) {
  PlumeModel model(p, seed);
  model.advance(60.0);
  const PlumeFrame f = frame_of(p);
  std::vector<double> c(41, 0.0);
  double count = 0.0;
  const auto samples = static_cast<long>(horizon_s / 0.1);
  for (long s = 0; s < samples; ++s) {
    model.advance(0.1);
    count += static_cast<double>(model.filament_count());
    for (int i = 0; i < 41; ++i) c[i] += model.concentration(f.at(downstream_m, -40.0 + 2.0 * i));
  }
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (int i = 0; i < 41; ++i) {
    const double y = -40.0 + 2.0 * i;
    s0 += c[i];
    s1 += c[i] * y;
    s2 += c[i] * y * y;
  }
  Profile out;
  out.centroid_m = s1 / s0;
  out.width_m = std::sqrt(s2 / s0 - out.centroid_m * out.centroid_m);
  out.mean_count = count / static_cast<double>(samples);
  return out;
}

TEST(PlumeModel, SteadyFilamentCountIsReleaseRateTimesResidenceTime) {
  const PlumeParams p;
  PlumeModel model(p, 12);
  model.advance(200.0);
  const FilamentStats before = model.filament_stats();
  double count = 0.0;
  const int samples = 6000;
  for (int s = 0; s < samples; ++s) {
    model.advance(0.1);
    count += static_cast<double>(model.filament_count());
  }
  const FilamentStats after = model.filament_stats();
  const double mean_count = count / samples;
  const double residence_s = (after.residence_sum_s - before.residence_sum_s) / double(after.removed - before.removed);
  // Little's law, N = lambda W, with W measured on the filaments that left.
  EXPECT_NEAR(mean_count, p.filaments.release_rate_hz * residence_s, 0.1 * mean_count);
  // And W is the transit from the source to the down-flow edge at the mean
  // speed, 80 m / 2 m/s = 40 s, give or take the meander.
  EXPECT_NEAR(residence_s, 40.0, 10.0);
  EXPECT_NEAR(mean_count, 400.0, 100.0);
}

TEST(PlumeModel, MeanConcentrationIsCentredOnTheMeanFlowLineAndWidensDownstream) {
  // 1500 s of 50 s-correlated meander: the centroid's sampling std is about
  // width / sqrt(25), i.e. ~1.3 m at 20 m and ~2.2 m at 50 m downstream.
  const PlumeParams p;
  const Profile near = mean_profile(p, 31, 20.0, 1500.0);
  const Profile far = mean_profile(p, 31, 50.0, 1500.0);
  EXPECT_LT(std::fabs(near.centroid_m), 4.0);
  EXPECT_LT(std::fabs(far.centroid_m), 7.0);
  EXPECT_GT(near.width_m, 1.0);
  EXPECT_GT(far.width_m, 1.3 * near.width_m);
}

// Centreline figures at the set-up of the pompy runs in world/README.md
// (scripts/pompy_compare.py): 60 s spin-up, then 600 s at dt = 0.01 s, probes
// on the mean-flow line 20 m and 50 m downstream at the source depth, a step
// "above" when the concentration exceeds 100 molecules/cm^3. Three seeds,
// both dispersion modes on the same flow realisations (the flow's stream does
// not depend on the filaments), computed once for the tests below.
class Centreline : public ::testing::Test {
 protected:
  struct Figures {
    double intermittency_20m = 0.0;  // mean over the seeds
    double intermittency_50m = 0.0;
    double encounters_20m = 0.0;     // per 600 s, mean over the seeds
    std::vector<double> per_seed_20m;
  };
  static Figures measure(FilamentDispersion dispersion) {
    PlumeParams p;
    p.filaments.dispersion = dispersion;
    Figures f;
    const std::uint64_t seeds[] = {41, 42, 43};
    for (const std::uint64_t seed : seeds) {
      const PlumeStatistics s = measure_plume_statistics(p, seed, PlumeStatisticsOptions{});
      f.per_seed_20m.push_back(s.probes.at(0).intermittency);
      f.intermittency_20m += s.probes.at(0).intermittency / 3.0;
      f.intermittency_50m += s.probes.at(1).intermittency / 3.0;
      f.encounters_20m += static_cast<double>(s.probes.at(0).encounters) / 3.0;
    }
    return f;
  }
  static void SetUpTestSuite() {
    three_d_ = measure(FilamentDispersion::k3d);
    flat_ = measure(FilamentDispersion::k2d);
  }
  // Intermittency at both probes within `factor` of pompy's either way, and
  // patchy, not one long passage: at least pompy's encounters / factor.
  static void expect_within_factor(const Figures& ours, const Figures& pompy, double factor) {
    EXPECT_GT(ours.intermittency_20m, pompy.intermittency_20m / factor);
    EXPECT_LT(ours.intermittency_20m, pompy.intermittency_20m * factor);
    EXPECT_GT(ours.intermittency_50m, pompy.intermittency_50m / factor);
    EXPECT_LT(ours.intermittency_50m, pompy.intermittency_50m * factor);
    EXPECT_GT(ours.encounters_20m, pompy.encounters_20m / factor);
  }
  static Figures three_d_;
  static Figures flat_;
};
Centreline::Figures Centreline::three_d_;
Centreline::Figures Centreline::flat_;

TEST_F(Centreline, ThreeDimensionalPlumeIsAsIntermittentAsPompys) {
  // pompy (Farrell et al. 2002, model_z_disp=True), the same set-up: 0.023 of
  // the steps above threshold at 20 m, 0.016 at 50 m, 90 encounters (issue 17).
  // Our flow grid is upwinded and bilinear where pompy's is central and
  // spline-interpolated. Ours over 30 seeds (100-129, plume_stats): 0.0435 ±
  // 0.0022 at 20 m, 0.0326 ± 0.0016 at 50 m (mean ± its standard error), about
  // twice pompy's one run; the mean of 3 seeds scatters by ± 0.007 / 0.005 (one
  // standard deviation), so a band of a factor of 3 about pompy's figures
  // leaves ours 3 of those inside it, while the flat plume (0.086-0.125 at
  // 20 m, 0.074-0.090 at 50 m) lies outside it.
  expect_within_factor(three_d_, {0.023, 0.016, 90.0, {}}, 3.0);
}

TEST_F(Centreline, FlatPlumeIsAsIntermittentAsPompysFlatOne) {
  // pompy with model_z_disp=False, the same set-up: 0.109 at 20 m, 0.080 at
  // 50 m, 243 encounters (issue 17); a band of a factor of 1.5.
  expect_within_factor(flat_, {0.109, 0.080, 243.0, {}}, 1.5);
}

TEST_F(Centreline, VerticalDispersionDilutesTheCentrelineOnTheSameFlow) {
  // A filament 10 s old (20 m downstream) has R = 0.105 m and is detectable
  // within r_t = R (2 ln(peak / threshold))^(1/2) = 0.37 m of its centre; its
  // depth offset is N(0, (0.2 sqrt(10))^2) = N(0, 0.63^2). Sampled at the
  // source depth, the share of its horizontal detection disc that remains is
  // E[(1 - dz^2 / r_t^2)+] = 0.30. Overlapping filaments and older ones
  // (meanders) move this; on the same flow the ratio must lie near it.
  for (std::size_t k = 0; k < flat_.per_seed_20m.size(); ++k) {
    const double ratio = three_d_.per_seed_20m[k] / flat_.per_seed_20m[k];
    EXPECT_GT(ratio, 0.2) << "seed " << k;
    EXPECT_LT(ratio, 0.55) << "seed " << k;
  }
}

TEST(PlumeModel, SameSeedGivesBitIdenticalStateOtherSeedDiffers) {
  const PlumeParams p;
  PlumeModel a(p, 99), b(p, 99), c(p, 100);
  a.advance(100.0);
  b.advance(100.0);
  c.advance(100.0);
  const FilamentView fa = a.filaments(), fb = b.filaments(), fc = c.filaments();
  ASSERT_EQ(fa.count, fb.count);
  EXPECT_EQ(0, std::memcmp(fa.x_m, fb.x_m, fa.count * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(fa.y_m, fb.y_m, fa.count * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(fa.r_sq_m2, fb.r_sq_m2, fa.count * sizeof(double)));
  const FlowGridView ga = a.flow_grid(), gb = b.flow_grid(), gc = c.flow_grid();
  EXPECT_EQ(0, std::memcmp(ga.u_mps, gb.u_mps, ga.nx * ga.ny * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(ga.v_mps, gb.v_mps, ga.nx * ga.ny * sizeof(double)));
  EXPECT_NE(0, std::memcmp(ga.u_mps, gc.u_mps, ga.nx * ga.ny * sizeof(double)));
  const std::size_t n = std::min(fa.count, fc.count);
  EXPECT_NE(0, std::memcmp(fa.x_m, fc.x_m, n * sizeof(double)));
}

TEST(PlumeModel, RotatedMeanFlowGivesRotatedPlumeStatistics) {
  // Turn area, source and mean flow by 90, 180 and 270 degrees: in the frame
  // of the mean flow the plume must look the same (same seed, so only the
  // statistics, not the realisation, are comparable).
  const Profile base = mean_profile(rotated_profile(0), 7, 20.0, 1000.0);
  for (int turns = 1; turns < 4; ++turns) {
    const Profile r = mean_profile(rotated_profile(turns), 7, 20.0, 1000.0);
    EXPECT_LT(std::fabs(r.centroid_m), 4.0) << turns * 90 << " deg";
    EXPECT_NEAR(r.width_m, base.width_m, 0.35 * base.width_m) << turns * 90 << " deg";
    EXPECT_NEAR(r.mean_count, base.mean_count, 0.15 * base.mean_count) << turns * 90 << " deg";
  }
}

TEST(PlumeModel, RejectsASourceOutsideTheArea) {
  PlumeParams p;
  p.source_m = {150.0, 0.0};
  EXPECT_THROW(PlumeModel(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace plume::world
