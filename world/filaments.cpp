#include "world/filaments.h"

#include <algorithm>
#include <cmath>

#include "world/filament_kernels.h"

namespace plume::world {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPerM3ToPerCm3 = 1e-6;

// R^2 = r0^2 + gamma (t - birth) for filaments [0, n) (Farrell et al. 2002's
// linear growth of a filament's squared radius). Cloned for AVX-512 and AVX2
// like the flow grid's rows: no clone fuses (-ffp-contract=off), so all round alike.
__attribute__((target_clones("avx512f", "avx2", "default"))) void grow_radii(const double* __restrict birth,
                                                                 double* __restrict r_sq, std::size_t n,
                                                                 double r0_sq, double gamma, double t_s) {
  for (std::size_t k = 0; k < n; ++k) r_sq[k] = r0_sq + gamma * (t_s - birth[k]);
}

}  // namespace

Filaments::Filaments(const FilamentParams& params, const Area& area, const Eigen::Vector2d& source_m,
                     double source_depth_m, std::uint64_t seed)
    : params_(params),
      area_(area),
      source_m_(source_m),
      source_depth_m_(source_depth_m),
      rng_(seed),
      noise_rng_(derive_seed(seed, "filament noise")),
      kernel_scale_(params.q_molecules / std::sqrt(8.0 * kPi * kPi * kPi) * kPerM3ToPerCm3),
      x_(params.max_filaments),
      y_(params.max_filaments),
      depth_(params.max_filaments),
      r_sq_(params.max_filaments),
      birth_(params.max_filaments),
      moved_x_(params.max_filaments),
      moved_y_(params.max_filaments),
      moved_depth_(params.max_filaments),
      noise_(3 * params.max_filaments) {
  const double peak_max = kernel_scale_ / (params.r0_sq_m2 * std::sqrt(params.r0_sq_m2));
  const double per_filament = params.concentration_tolerance_per_cm3 / static_cast<double>(params.max_filaments);
  cutoff_sq_ = peak_max > per_filament ? 2.0 * std::log(peak_max / per_filament) : 0.0;
  next_release_s_ = rng_.exponential(params.release_rate_hz);
}

double Filaments::cutoff_radius_factor() const { return std::sqrt(cutoff_sq_); }

void Filaments::step(const FlowField& flow, double t_s, double dt_s) {
  const double t_end = t_s + dt_s;
  const bool vertical = params_.dispersion == FilamentDispersion::k3d;
  const std::size_t draws = vertical ? 3 : 2;
  const double spread = params_.centre_rel_dispersion_m_per_sqrt_s * std::sqrt(dt_s);
  const double r0_sq = params_.r0_sq_m2;
  const double gamma = params_.gamma_m2ps;
  // Locals, so that the stores below cannot be taken for writes to them.
  const GridSampler grid = flow.sampler();
  const Area area = area_;
  noise_rng_.fill(noise_.data(), draws * count_);
  // Fast path: move every filament at once. Up to the first that left, that is
  // exactly the loop below (filament i takes the noise of iteration i); from there on the
  // loop's swap-remove order decides which filament takes which draws, so the
  // loop finishes the step from that filament (about 1 step in 10 at the paper
  // profile has a removal).
  const bool any_left = advect_all(grid, area, x_.data(), y_.data(), depth_.data(), noise_.data(), draws, count_,
                                   dt_s, spread, moved_x_.data(), moved_y_.data(), moved_depth_.data());
  std::size_t first_left = count_;
  if (any_left) {
    first_left = 0;
    while (area.contains({moved_x_[first_left], moved_y_[first_left]})) ++first_left;
  }
  if (first_left == count_) {
    x_.swap(moved_x_);
    y_.swap(moved_y_);
    depth_.swap(moved_depth_);
  } else {
    std::copy_n(moved_x_.data(), first_left, x_.data());
    std::copy_n(moved_y_.data(), first_left, y_.data());
    std::copy_n(moved_depth_.data(), first_left, depth_.data());
  }
  double* __restrict xs = x_.data();
  double* __restrict ys = y_.data();
  double* __restrict zs = depth_.data();
  double* __restrict r_sq = r_sq_.data();
  double* __restrict birth = birth_.data();
  grow_radii(birth, r_sq, first_left, r0_sq, gamma, t_end);
  // Iteration m takes the draws noise[m], noise[n + m], noise[2 n + m]
  // (n = the live filaments at the step's start): up to the first removal m
  // is the filament's index, as in advect_all.
  const float* __restrict dw_x = noise_.data();
  const float* __restrict dw_y = dw_x + count_;
  const float* __restrict dw_z = dw_y + count_;
  std::size_t n = count_;
  std::size_t i = first_left;
  for (std::size_t m = first_left; i < n; ++m) {
    // Euler-Maruyama: dp = u(p) dt + sigma dW, u horizontal; live filaments
    // are inside the area.
    const Eigen::Vector2d u = grid.at(xs[i], ys[i]);
    const double x = xs[i] + u.x() * dt_s + spread * dw_x[m];
    const double y = ys[i] + u.y() * dt_s + spread * dw_y[m];
    const double z = vertical ? zs[i] + spread * dw_z[m] : zs[i];
    if (x < area.x_min_m || x > area.x_max_m || y < area.y_min_m || y > area.y_max_m) {
      ++stats_.removed;
      stats_.residence_sum_s += t_end - birth[i];
      // Swap-remove: the last filament, not yet moved this step, takes slot i.
      --n;
      xs[i] = xs[n];
      ys[i] = ys[n];
      zs[i] = zs[n];
      r_sq[i] = r_sq[n];
      birth[i] = birth[n];
      continue;
    }
    xs[i] = x;
    ys[i] = y;
    zs[i] = z;
    r_sq[i] = r0_sq + gamma * (t_end - birth[i]);
    ++i;
  }
  count_ = n;
  while (next_release_s_ < t_end) {
    if (count_ < params_.max_filaments) {
      xs[count_] = source_m_.x();
      ys[count_] = source_m_.y();
      zs[count_] = source_depth_m_;
      birth[count_] = next_release_s_;
      r_sq[count_] = r0_sq + gamma * (t_end - next_release_s_);
      ++count_;
      ++stats_.released;
    } else {
      ++stats_.dropped_at_capacity;
    }
    next_release_s_ += rng_.exponential(params_.release_rate_hz);
  }
}

double Filaments::concentration(const Eigen::Vector2d& p_m, double depth_m) const {
  return kernel_scale_ * kernel_sum(x_.data(), y_.data(), depth_.data(), r_sq_.data(), count_, p_m.x(), p_m.y(), depth_m,
                                    cutoff_sq_);
}

}  // namespace plume::world
