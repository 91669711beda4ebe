#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "world/area.h"
#include "world/flow_field.h"
#include "world/plume_params.h"
#include "world/normal_stream.h"
#include "world/random.h"

namespace plume::world {

// Read-only view of the live filaments (structure of arrays, `count` valid
// entries each). Order is storage order: it changes as filaments leave. Valid
// until the next step (a step may swap the arrays).
struct FilamentView {
  std::size_t count = 0;
  const double* x_m = nullptr;
  const double* y_m = nullptr;
  const double* depth_m = nullptr;  // positive down
  const double* r_sq_m2 = nullptr;
  const double* birth_s = nullptr;
};

// Totals since construction, for checks and reports.
struct FilamentStats {
  std::uint64_t released = 0;
  std::uint64_t removed = 0;              // left the area
  std::uint64_t dropped_at_capacity = 0;  // releases lost to a full store
  double residence_sum_s = 0.0;           // sum of the ages of removed filaments
};

// Farrell et al. 2002 odour filaments in fixed-capacity structure-of-arrays
// storage: Poisson release at the source, advection by the interpolated
// (horizontal) flow plus centre-relative white noise (Euler-Maruyama) in x, y
// and, with FilamentDispersion::k3d, depth; R^2 = R0^2 + gamma*age; removal on
// leaving the area (horizontally: the model has no surface or bottom);
// concentration as a sum of 3-D Gaussian kernels.
class Filaments {
 public:
  Filaments(const FilamentParams& params, const Area& area, const Eigen::Vector2d& source_m, double source_depth_m,
            std::uint64_t seed);

  // Moves the live filaments over [t_s, t_s + dt_s] in `flow`, removes those
  // that left the area, then releases the filaments whose Poisson release
  // times fall in the interval. No allocation.
  void step(const FlowField& flow, double t_s, double dt_s);

  // Sum over filaments of Q / ((8 pi^3)^(1/2) R^3) exp(-r^2 / (2 R^2)) at
  // (p_m, depth_m), r the 3-D distance, molecules/cm^3 (Farrell et al. 2002).
  // Filaments with r > c R are skipped; see cutoff_radius_factor().
  double concentration(const Eigen::Vector2d& p_m, double depth_m) const;

  // c in r > c R: each skipped filament contributes at most
  // tolerance / max_filaments, because its kernel is below
  // peak(R0) exp(-c^2 / 2) = tolerance / max_filaments (R >= R0 always).
  double cutoff_radius_factor() const;

  std::size_t count() const { return count_; }
  FilamentView view() const { return {count_, x_.data(), y_.data(), depth_.data(), r_sq_.data(), birth_.data()}; }
  const FilamentStats& stats() const { return stats_; }

 private:
  FilamentParams params_;
  Area area_;
  Eigen::Vector2d source_m_;
  double source_depth_m_;
  Rng rng_;              // release times
  NormalStream noise_rng_;  // the filaments' Euler-Maruyama noise
  double kernel_scale_;  // Q / (8 pi^3)^(1/2), converted to molecules/cm^3 for R in m
  double cutoff_sq_;     // c^2
  double next_release_s_;
  std::size_t count_ = 0;
  std::vector<double> x_;
  std::vector<double> y_;
  std::vector<double> depth_;
  std::vector<double> r_sq_;
  std::vector<double> birth_;
  std::vector<double> moved_x_;  // the step's new positions before removals (swapped with x_ etc.)
  std::vector<double> moved_y_;
  std::vector<double> moved_depth_;
  std::vector<float> noise_;  // a step's N(0, 1) draws: n for x, n for y, n for depth (k3d), n live filaments
  FilamentStats stats_;
};

}  // namespace plume::world
