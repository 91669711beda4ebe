#include "world/flow_field.h"

#include <cmath>

namespace plume::world {
namespace {

// Fraction of the monotonicity limit a substep may use.
constexpr double kStabilityFraction = 0.5;
// Steps between exact recomputations of the field's largest |u| and |v|.
constexpr std::size_t kMaxRefreshSteps = 100;

// One interior row of the explicit upwind / central-diffusion update, nodes
// 1 .. n_end - 1. s, c, n: the rows below, at and above (y - dy, y, y + dy).
// A separate function with restrict pointers so that the compiler vectorises
// it; cloned for AVX-512 and AVX2 (8 or 4 doubles a register instead of
// SSE2's 2), chosen at load time. The core builds with -ffp-contract=off, so
// no clone fuses a multiply and an add: all round every product and sum
// alike and give bit-identical fields.
__attribute__((target_clones("avx512f", "avx2", "default"))) void update_row(const double* __restrict us, const double* __restrict uc_row, const double* __restrict un_row,
                const double* __restrict vs, const double* __restrict vc_row, const double* __restrict vn_row,
                double* __restrict u_out, double* __restrict v_out, std::size_t n_end, double ax, double ay,
                double cx, double cy) {
  for (std::size_t i = 1; i < n_end; ++i) {
    const double uc = uc_row[i];
    const double vc = vc_row[i];
    const double up = uc > 0.0 ? uc : 0.0;
    const double um = uc < 0.0 ? uc : 0.0;
    const double vp = vc > 0.0 ? vc : 0.0;
    const double vm = vc < 0.0 ? vc : 0.0;
    // Backward and forward differences in x and y for both components.
    const double ux_b = uc - uc_row[i - 1];
    const double ux_f = uc_row[i + 1] - uc;
    const double uy_b = uc - us[i];
    const double uy_f = un_row[i] - uc;
    const double vx_b = vc - vc_row[i - 1];
    const double vx_f = vc_row[i + 1] - vc;
    const double vy_b = vc - vs[i];
    const double vy_f = vn_row[i] - vc;
    // f_new = f - h (u f_x + v f_y)_upwind + h/2 (K_x f_xx + K_y f_yy), f = u, v
    u_out[i] =
        uc - ax * (up * ux_b + um * ux_f) - ay * (vp * uy_b + vm * uy_f) + cx * (ux_f - ux_b) + cy * (uy_f - uy_b);
    v_out[i] =
        vc - ax * (up * vx_b + um * vx_f) - ay * (vp * vy_b + vm * vy_f) + cx * (vx_f - vx_b) + cy * (vy_f - vy_b);
  }
}

}  // namespace

FlowField::FlowField(const FlowParams& params, const Area& area, std::uint64_t seed)
    : params_(params),
      area_(area),
      rng_(seed),
      nx_(params.nodes_x),
      ny_(params.nodes_y),
      dx_(area.width_m() / static_cast<double>(params.nodes_x - 1)),
      dy_(area.height_m() / static_cast<double>(params.nodes_y - 1)),
      inv_dx_(1.0 / dx_),
      inv_dy_(1.0 / dy_),
      fraction_x_(nx_),
      fraction_y_(ny_),
      u_(nx_ * ny_),
      v_(nx_ * ny_),
      u_next_(nx_ * ny_),
      v_next_(nx_ * ny_) {
  for (std::size_t i = 0; i < nx_; ++i) fraction_x_[i] = static_cast<double>(i) / static_cast<double>(nx_ - 1);
  for (std::size_t j = 0; j < ny_; ++j) fraction_y_[j] = static_cast<double>(j) / static_cast<double>(ny_ - 1);
  for (auto& n : noise_) {
    n = ColouredNoise(params.noise_gain_m_per_sqrt_s, params.noise_damping, params.noise_bandwidth_radps);
    n.reset_stationary(rng_);
  }
  for (std::size_t c = 0; c < 4; ++c) {
    corner_u_[c] = params_.mean_mps.x() + noise_[c].value();
    corner_v_[c] = params_.mean_mps.y() + noise_[4 + c].value();
  }
  // Start from the bilinear blend of the corners, which matches the edges.
  for (std::size_t j = 0; j < ny_; ++j) {
    const double ty = fraction_y_[j];
    for (std::size_t i = 0; i < nx_; ++i) {
      const double tx = fraction_x_[i];
      const double w[4] = {(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty};
      double u = 0.0;
      double v = 0.0;
      for (std::size_t c = 0; c < 4; ++c) {
        u += w[c] * corner_u_[c];
        v += w[c] * corner_v_[c];
      }
      u_[j * nx_ + i] = u;
      v_[j * nx_ + i] = v;
    }
  }
  u_next_ = u_;
  v_next_ = v_;
  refresh_max_abs();
}

void FlowField::write_edges(std::vector<double>& u, std::vector<double>& v) const {
  // Corners: 0 = (x_min, y_min), 1 = (x_max, y_min), 2 = (x_min, y_max), 3 = (x_max, y_max).
  const std::size_t top = (ny_ - 1) * nx_;
  for (std::size_t i = 0; i < nx_; ++i) {
    const double t = fraction_x_[i];
    u[i] = corner_u_[0] + t * (corner_u_[1] - corner_u_[0]);
    v[i] = corner_v_[0] + t * (corner_v_[1] - corner_v_[0]);
    u[top + i] = corner_u_[2] + t * (corner_u_[3] - corner_u_[2]);
    v[top + i] = corner_v_[2] + t * (corner_v_[3] - corner_v_[2]);
  }
  for (std::size_t j = 1; j + 1 < ny_; ++j) {
    const double t = fraction_y_[j];
    const std::size_t left = j * nx_;
    const std::size_t right = left + nx_ - 1;
    u[left] = corner_u_[0] + t * (corner_u_[2] - corner_u_[0]);
    v[left] = corner_v_[0] + t * (corner_v_[2] - corner_v_[0]);
    u[right] = corner_u_[1] + t * (corner_u_[3] - corner_u_[1]);
    v[right] = corner_v_[1] + t * (corner_v_[3] - corner_v_[1]);
  }
}

void FlowField::step(double dt_s) {
  for (auto& n : noise_) n.step(dt_s, rng_);
  // Monotone scheme, so a maximum principle: the new field lies within the
  // range of the old field and the new edges. max_abs_*_ therefore stays a
  // bound on |u| and |v| when it only grows with the corners; it is made
  // tight again every kMaxRefreshSteps steps.
  if (++steps_since_refresh_ >= kMaxRefreshSteps) {
    refresh_max_abs();
    steps_since_refresh_ = 0;
  }
  for (std::size_t c = 0; c < 4; ++c) {
    corner_u_[c] = params_.mean_mps.x() + noise_[c].value();
    corner_v_[c] = params_.mean_mps.y() + noise_[4 + c].value();
    max_abs_u_ = std::max(max_abs_u_, std::fabs(corner_u_[c]));
    max_abs_v_ = std::max(max_abs_v_, std::fabs(corner_v_[c]));
  }
  write_edges(u_, v_);
  write_edges(u_next_, v_next_);

  const double rate_bound = max_abs_u_ * inv_dx_ + max_abs_v_ * inv_dy_ + params_.k_x_m2ps * inv_dx_ * inv_dx_ +
                            params_.k_y_m2ps * inv_dy_ * inv_dy_;
  const double n_needed = std::ceil(dt_s * rate_bound / kStabilityFraction);
  const std::size_t n = n_needed > 1.0 ? static_cast<std::size_t>(n_needed) : 1;
  const double h = dt_s / static_cast<double>(n);
  for (std::size_t s = 0; s < n; ++s) substep(h);
  last_substeps_ = n;
}

void FlowField::substep(double h) {
  const double ax = h * inv_dx_;
  const double ay = h * inv_dy_;
  const double cx = h * 0.5 * params_.k_x_m2ps * inv_dx_ * inv_dx_;
  const double cy = h * 0.5 * params_.k_y_m2ps * inv_dy_ * inv_dy_;
  const double* u = u_.data();
  const double* v = v_.data();
  const std::size_t nx = nx_;
  for (std::size_t j = 1; j + 1 < ny_; ++j) {
    const std::size_t row = j * nx;
    update_row(u + row - nx, u + row, u + row + nx, v + row - nx, v + row, v + row + nx, u_next_.data() + row,
               v_next_.data() + row, nx - 1, ax, ay, cx, cy);
  }
  u_.swap(u_next_);
  v_.swap(v_next_);
}

void FlowField::refresh_max_abs() {
  double max_u = 0.0;
  double max_v = 0.0;
  for (std::size_t k = 0; k < u_.size(); ++k) {
    max_u = std::max(max_u, std::fabs(u_[k]));
    max_v = std::max(max_v, std::fabs(v_[k]));
  }
  max_abs_u_ = max_u;
  max_abs_v_ = max_v;
}

FlowGridView FlowField::grid() const {
  FlowGridView g;
  g.nx = nx_;
  g.ny = ny_;
  g.origin_m = Eigen::Vector2d(area_.x_min_m, area_.y_min_m);
  g.spacing_m = Eigen::Vector2d(dx_, dy_);
  g.u_mps = u_.data();
  g.v_mps = v_.data();
  return g;
}

}  // namespace plume::world
