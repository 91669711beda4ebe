#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "world/area.h"
#include "world/coloured_noise.h"
#include "world/plume_params.h"
#include "world/random.h"

namespace plume::world {

// Read-only view of the flow grid. Node (i, j) sits at
// origin_m + (i * spacing_m.x(), j * spacing_m.y()); its components are
// u_mps[j * nx + i] and v_mps[j * nx + i] (row-major, x fastest).
struct FlowGridView {
  std::size_t nx = 0;
  std::size_t ny = 0;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d spacing_m = Eigen::Vector2d::Zero();
  const double* u_mps = nullptr;
  const double* v_mps = nullptr;

  double u(std::size_t i, std::size_t j) const { return u_mps[j * nx + i]; }
  double v(std::size_t i, std::size_t j) const { return v_mps[j * nx + i]; }
  Eigen::Vector2d node_m(std::size_t i, std::size_t j) const {
    return origin_m + Eigen::Vector2d(static_cast<double>(i) * spacing_m.x(), static_cast<double>(j) * spacing_m.y());
  }
};

// Bilinear interpolation on the flow grid for points inside the area.
struct GridSampler {
  const double* u;
  const double* v;
  double x0_m;
  double y0_m;
  double inv_dx;
  double inv_dy;
  std::int64_t nx;
  std::int64_t i_max;  // last cell index along x (nodes - 2)
  std::int64_t j_max;

  Eigen::Vector2d at(double x_m, double y_m) const {
    const double fx = (x_m - x0_m) * inv_dx;
    const double fy = (y_m - y0_m) * inv_dy;
    // fx in [0, nx - 1]; the last node row/column belongs to the cell before.
    const std::int64_t i = std::min(static_cast<std::int64_t>(fx), i_max);
    const std::int64_t j = std::min(static_cast<std::int64_t>(fy), j_max);
    const double tx = fx - static_cast<double>(i);
    const double ty = fy - static_cast<double>(j);
    const std::int64_t k = j * nx + i;
    const double w00 = (1.0 - tx) * (1.0 - ty);
    const double w10 = tx * (1.0 - ty);
    const double w01 = (1.0 - tx) * ty;
    const double w11 = tx * ty;
    return {w00 * u[k] + w10 * u[k + 1] + w01 * u[k + nx] + w11 * u[k + nx + 1],
            w00 * v[k] + w10 * v[k + 1] + w01 * v[k + nx] + w11 * v[k + nx + 1]};
  }
};

// Farrell et al. 2002 flow model on a regular grid over the area:
// * corners: mean + coloured noise per component (ColouredNoise);
// * edges: linear between their two corners;
// * interior: u_t = -(u.grad)u + 1/2 (K_x u_xx + K_y u_yy), same for v,
//   explicit Euler with first-order upwind advection and central diffusion.
// That scheme is monotone (each new value a convex combination of old ones)
// when dt (|u|/dx + |v|/dy + K_x/dx^2 + K_y/dy^2) <= 1; the step is split
// into substeps so that this number stays <= 1/2. At the paper profile it is
// about 0.012 per 0.01 s step, so one substep. Central advection would need
// grid Peclet |u| dx / (K/2) <= 2, which the noisy boundary breaks (|u| > 2).
class FlowField {
 public:
  FlowField(const FlowParams& params, const Area& area, std::uint64_t seed);

  // Advance by dt_s: corner noise, edges, then the interior. No allocation.
  void step(double dt_s);

  // Bilinear interpolation of the grid; points outside the area are clamped
  // to its border.
  Eigen::Vector2d velocity(const Eigen::Vector2d& p_m) const { return velocity(p_m.x(), p_m.y()); }
  Eigen::Vector2d velocity(double x_m, double y_m) const {
    const double x = std::clamp(x_m, area_.x_min_m, area_.x_max_m);
    const double y = std::clamp(y_m, area_.y_min_m, area_.y_max_m);
    return velocity_inside(x, y);
  }
  // The same for a point known to lie in the area (no clamping).
  Eigen::Vector2d velocity_inside(double x_m, double y_m) const { return sampler().at(x_m, y_m); }
  // A by-value interpolator over the current grid, for hot loops: held in a
  // local, its fields stay in registers while the loop stores doubles.
  GridSampler sampler() const {
    return {u_.data(), v_.data(), area_.x_min_m, area_.y_min_m, inv_dx_, inv_dy_,
            static_cast<std::int64_t>(nx_), static_cast<std::int64_t>(nx_) - 2, static_cast<std::int64_t>(ny_) - 2};
  }

  FlowGridView grid() const;
  // Corner noise, index = component * 4 + corner, corners in the order
  // (x_min, y_min), (x_max, y_min), (x_min, y_max), (x_max, y_max).
  const std::array<ColouredNoise, 8>& corner_noise() const { return noise_; }
  // Substeps used by the last step (stability control).
  std::size_t last_substeps() const { return last_substeps_; }

 private:
  void write_edges(std::vector<double>& u, std::vector<double>& v) const;
  void substep(double dt_s);
  void refresh_max_abs();

  FlowParams params_;
  Area area_;
  Rng rng_;
  std::size_t nx_;
  std::size_t ny_;
  double dx_;
  double dy_;
  double inv_dx_;
  double inv_dy_;
  std::array<ColouredNoise, 8> noise_;
  std::array<double, 4> corner_u_{};
  std::array<double, 4> corner_v_{};
  // i / (nx - 1) and j / (ny - 1): a node's place between its edge's corners,
  // computed once (write_edges runs twice a step).
  std::vector<double> fraction_x_;
  std::vector<double> fraction_y_;
  std::vector<double> u_;
  std::vector<double> v_;
  std::vector<double> u_next_;
  std::vector<double> v_next_;
  double max_abs_u_ = 0.0;  // bounds on |u| and |v| over the grid
  double max_abs_v_ = 0.0;
  std::size_t steps_since_refresh_ = 0;
  std::size_t last_substeps_ = 1;
};

}  // namespace plume::world
