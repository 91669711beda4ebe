#include "world/filament_kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "world/flow_field.h"
#include "world/plume_params.h"
#include "world/random.h"

namespace plume::world {
namespace {

// The kernels must give the plume of the portable loops bit for bit on every
// x86-64 (a seed means the same results everywhere): compared here against
// those loops written out plainly, with counts that leave a remainder after
// the 4-wide groups and filaments that cross every border.
struct Cloud {
  std::vector<double> x, y, z, r_sq;
  std::vector<float> dw;  // the noise stream's single-precision draws
};

Cloud random_cloud(std::size_t n, std::size_t draws, const Area& a, std::uint64_t seed) {
  Rng rng(seed);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    // Some on the border, so that their noise carries them out.
    const double u = rng.uniform01();
    c.x.push_back(i % 7 == 0 ? a.x_max_m : a.x_min_m + u * a.width_m());
    c.y.push_back(i % 11 == 0 ? a.y_min_m : a.y_min_m + rng.uniform01() * a.height_m());
    c.z.push_back(10.0 + rng.normal());
    c.r_sq.push_back(0.001 + 0.04 * rng.uniform01());
  }
  c.dw.resize(draws * n);
  for (float& w : c.dw) w = static_cast<float>(rng.normal());
  return c;
}

TEST(FilamentKernels, MoveEqualsTheGridSamplerLoopBitForBit) {
  const PlumeParams p;
  FlowField flow(p.flow, p.area, 5);
  for (int k = 0; k < 300; ++k) flow.step(p.dt_s);  // a field with structure
  const GridSampler grid = flow.sampler();
  const double dt = 0.01;
  const double spread = 0.2 * std::sqrt(dt) * 40.0;  // large, so that border filaments leave
  // Every variant this processor runs; counts that leave remainders after
  // the 8-wide groups (4-wide, then scalar) and after the 4-wide ones.
  std::vector<KernelIsa> isas{KernelIsa::kPortable};
  if (best_kernel_isa() != KernelIsa::kPortable) isas.push_back(KernelIsa::kAvx2);
  if (best_kernel_isa() == KernelIsa::kAvx512) isas.push_back(KernelIsa::kAvx512);
  for (const KernelIsa isa : isas)
  for (const std::size_t draws : {std::size_t{2}, std::size_t{3}}) {
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{3}, std::size_t{4}, std::size_t{8},
                                std::size_t{13}, std::size_t{403}, std::size_t{407}}) {
      const Cloud c = random_cloud(n, draws, p.area, 100 + n);
      std::vector<double> xo(n), yo(n), zo(n);
      const bool left = advect_all(grid, p.area, c.x.data(), c.y.data(), c.z.data(), c.dw.data(), draws, n, dt, spread,
                                   xo.data(), yo.data(), zo.data(), isa);
      bool any_outside = false;
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d u = grid.at(c.x[i], c.y[i]);
        const double x = c.x[i] + u.x() * dt + spread * c.dw[i];
        const double y = c.y[i] + u.y() * dt + spread * c.dw[n + i];
        const double z = draws == 3 ? c.z[i] + spread * c.dw[2 * n + i] : c.z[i];
        const int v = static_cast<int>(isa);
        EXPECT_EQ(xo[i], x) << "isa " << v << " draws " << draws << " n " << n << " i " << i;
        EXPECT_EQ(yo[i], y) << "isa " << v << " draws " << draws << " n " << n << " i " << i;
        EXPECT_EQ(zo[i], z) << "isa " << v << " draws " << draws << " n " << n << " i " << i;
        any_outside |= !p.area.contains({x, y});
      }
      EXPECT_EQ(left, any_outside) << "isa " << static_cast<int>(isa) << " draws " << draws << " n " << n;
      if (n >= 403) {
        EXPECT_TRUE(any_outside) << "the test must include filaments that leave";
      }
    }
  }
}

TEST(FilamentKernels, KernelSumEqualsThePlainLoopBitForBit) {
  const Area area;
  const Cloud c = random_cloud(1001, 3, area, 9);
  const double c_sq = 7.4 * 7.4;
  Rng rng(4);
  int nonzero = 0;
  for (int q = 0; q < 200; ++q) {
    // Half the queries on a filament's centre, so that some kernels count.
    const std::size_t near = static_cast<std::size_t>(rng.uniform01() * 1001.0);
    const double px = q % 2 == 0 ? c.x[near] + 0.05 : area.x_min_m + rng.uniform01() * area.width_m();
    const double py = q % 2 == 0 ? c.y[near] : area.y_min_m + rng.uniform01() * area.height_m();
    const double pz = q % 2 == 0 ? c.z[near] : 10.0;
    for (const std::size_t n : {std::size_t{1001}, std::size_t{1000}, std::size_t{2}}) {
      double expected = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double dx = c.x[i] - px;
        const double dy = c.y[i] - py;
        const double dz = c.z[i] - pz;
        const double d_sq = dx * dx + dy * dy + dz * dz;
        if (d_sq < c_sq * c.r_sq[i]) expected += std::exp(-0.5 * d_sq / c.r_sq[i]) / (c.r_sq[i] * std::sqrt(c.r_sq[i]));
      }
      EXPECT_EQ(kernel_sum(c.x.data(), c.y.data(), c.z.data(), c.r_sq.data(), n, px, py, pz, c_sq), expected)
          << "query " << q << " n " << n;
      nonzero += expected > 0.0;
    }
  }
  EXPECT_GT(nonzero, 100);
}

}  // namespace
}  // namespace plume::world
