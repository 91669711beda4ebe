#include "world/filaments.h"

#include <gtest/gtest.h>

#include <cmath>

#include "world/plume_model.h"

namespace plume::world {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The kernel sum without any cut-off, straight from Farrell et al. 2002:
// Q / ((8 pi^3)^(1/2) R^3) exp(-r^2 / (2 R^2)), r the 3-D distance, in
// molecules/cm^3.
double exact_concentration(const FilamentView& f, double q, const Eigen::Vector3d& p) {
  double sum = 0.0;
  for (std::size_t i = 0; i < f.count; ++i) {
    const double r_sq = (Eigen::Vector3d(f.x_m[i], f.y_m[i], f.depth_m[i]) - p).squaredNorm();
    const double big_r = std::sqrt(f.r_sq_m2[i]);
    sum += q / (std::sqrt(8.0 * kPi * kPi * kPi) * big_r * big_r * big_r) * std::exp(-r_sq / (2.0 * f.r_sq_m2[i]));
  }
  return sum * 1e-6;
}

TEST(Filaments, CutOffChangesNoReadingByMoreThanTheTolerance) {
  const PlumeParams p;
  PlumeModel model(p, 17);
  model.advance(90.0);
  const FilamentView f = model.filaments();
  ASSERT_GT(f.count, 200u);
  double max_error = 0.0;
  double max_reading = 0.0;
  Rng rng(2);
  for (int k = 0; k < 3000; ++k) {
    // Half the points on filament centres' neighbourhoods, half anywhere
    // within 2 m of the source depth.
    Eigen::Vector3d q;
    if (k % 2 == 0) {
      const auto i = static_cast<std::size_t>(rng.uniform01() * static_cast<double>(f.count));
      q = Eigen::Vector3d(f.x_m[i], f.y_m[i], f.depth_m[i]) +
          0.5 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    } else {
      q = Eigen::Vector3d(100.0 * rng.uniform01(), -50.0 + 100.0 * rng.uniform01(),
                          p.source_depth_m - 2.0 + 4.0 * rng.uniform01());
    }
    const double exact = exact_concentration(f, p.filaments.q_molecules, q);
    max_error = std::max(max_error, std::fabs(model.concentration(q.head<2>(), q.z()) - exact));
    max_reading = std::max(max_reading, exact);
  }
  EXPECT_LE(max_error, p.filaments.concentration_tolerance_per_cm3);
  EXPECT_GT(max_reading, 1000.0);  // the points did hit the plume
}

TEST(Filaments, RadiusGrowsAsR0SquaredPlusGammaAge) {
  const PlumeParams p;
  PlumeModel model(p, 3);
  model.advance(30.0);
  const FilamentView f = model.filaments();
  ASSERT_GT(f.count, 100u);
  for (std::size_t i = 0; i < f.count; ++i) {
    const double age = model.time_s() - f.birth_s[i];
    ASSERT_GE(age, 0.0);
    ASSERT_NEAR(f.r_sq_m2[i], p.filaments.r0_sq_m2 + p.filaments.gamma_m2ps * age, 1e-12);
  }
}

TEST(Filaments, ReleaseIsPoissonAtTheConfiguredRate) {
  PlumeParams p;
  PlumeModel model(p, 5);
  model.advance(1000.0);
  // Poisson(10 * 1000): std 100.
  EXPECT_NEAR(static_cast<double>(model.filament_stats().released), 10000.0, 400.0);
  EXPECT_EQ(model.filament_stats().dropped_at_capacity, 0u);
}

TEST(Filaments, AllLiveFilamentsAreInsideTheAreaAndCapacityHolds) {
  PlumeParams p;
  p.filaments.max_filaments = 50;
  PlumeModel model(p, 6);
  for (int k = 0; k < 6000; ++k) {
    model.step();
    ASSERT_LE(model.filament_count(), 50u);
  }
  const FilamentView f = model.filaments();
  for (std::size_t i = 0; i < f.count; ++i) EXPECT_TRUE(p.area.contains({f.x_m[i], f.y_m[i]}));
  EXPECT_GT(model.filament_stats().dropped_at_capacity, 0u);
}

// sigma estimated from filaments of about 20 s of age in a uniform flow (no
// corner noise): the root mean square of (offset from the source / sqrt(age))
// across the flow and in depth.
struct DispersionEstimate {
  double cross_m_per_sqrt_s = 0.0;
  double depth_m_per_sqrt_s = 0.0;
  double largest_depth_offset_m = 0.0;
  long filaments = 0;
};

DispersionEstimate dispersion_at_20_s(FilamentDispersion dispersion) {
  PlumeParams p;
  p.flow.noise_gain_m_per_sqrt_s = 0.0;
  p.filaments.dispersion = dispersion;
  PlumeModel model(p, 8);
  double cross_sq = 0.0;
  double depth_sq = 0.0;
  DispersionEstimate out;
  for (int k = 0; k < 50; ++k) {
    model.advance(2.0);
    const FilamentView f = model.filaments();
    for (std::size_t i = 0; i < f.count; ++i) {
      const double dz = f.depth_m[i] - p.source_depth_m;
      out.largest_depth_offset_m = std::max(out.largest_depth_offset_m, std::fabs(dz));
      const double age = model.time_s() - f.birth_s[i];
      if (age > 19.5 && age < 20.5) {
        cross_sq += f.y_m[i] * f.y_m[i] / age;
        depth_sq += dz * dz / age;
        ++out.filaments;
      }
    }
  }
  out.cross_m_per_sqrt_s = std::sqrt(cross_sq / static_cast<double>(out.filaments));
  out.depth_m_per_sqrt_s = std::sqrt(depth_sq / static_cast<double>(out.filaments));
  return out;
}

TEST(Filaments, CentreRelativeDispersionSpreadsAsSigmaRootTAcrossAndInDepth) {
  // Farrell et al. 2002 / pompy (model_z_disp=True): the same sigma in x, y
  // and z, so filaments of age a spread sigma sqrt(a) = 0.2 m/sqrt(s) *
  // sqrt(20 s) = 0.89 m across the flow and in depth. ~500 filaments: the
  // estimate's relative std is about 1/sqrt(2 * 500) = 3 %.
  const DispersionEstimate e = dispersion_at_20_s(FilamentDispersion::k3d);
  ASSERT_GT(e.filaments, 300);
  EXPECT_NEAR(e.cross_m_per_sqrt_s, 0.2, 0.02);
  EXPECT_NEAR(e.depth_m_per_sqrt_s, 0.2, 0.02);
}

TEST(Filaments, FlatDispersionKeepsEveryFilamentAtTheSourceDepth) {
  const DispersionEstimate e = dispersion_at_20_s(FilamentDispersion::k2d);
  ASSERT_GT(e.filaments, 300);
  EXPECT_NEAR(e.cross_m_per_sqrt_s, 0.2, 0.02);
  EXPECT_EQ(e.largest_depth_offset_m, 0.0);
}

TEST(Filaments, ConcentrationFallsWithDepthAsTheThreeDimensionalKernel) {
  // One filament alone (flat dispersion, no flow noise, so it sits at the
  // source depth): a reading dz below it is exp(-dz^2 / (2 R^2)) of the
  // reading at its depth.
  PlumeParams p;
  p.flow.noise_gain_m_per_sqrt_s = 0.0;
  p.filaments.dispersion = FilamentDispersion::k2d;
  p.filaments.max_filaments = 1;
  PlumeModel model(p, 21);
  model.advance(5.0);
  const FilamentView f = model.filaments();
  ASSERT_EQ(f.count, 1u);
  const Eigen::Vector2d at(f.x_m[0], f.y_m[0]);
  const double level = model.concentration(at, p.source_depth_m);
  ASSERT_GT(level, 1e4);
  for (const double dz : {0.05, 0.1, 0.2}) {
    EXPECT_NEAR(model.concentration(at, p.source_depth_m + dz) / level, std::exp(-dz * dz / (2.0 * f.r_sq_m2[0])),
                1e-12);
    EXPECT_NEAR(model.concentration(at, p.source_depth_m - dz), model.concentration(at, p.source_depth_m + dz),
                1e-12 * level);
  }
  EXPECT_EQ(model.concentration(at), level);  // no depth given: the source depth
}

}  // namespace
}  // namespace plume::world
