#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "world/filaments.h"
#include "world/flow_field.h"
#include "world/plume_params.h"

namespace plume::world {

// The plume world: Farrell et al. 2002's flow field and odour filaments,
// advanced together at params.dt_s. Deterministic given (params, seed): the
// flow and the filaments draw from separate streams derived from the seed,
// so changing a filament parameter leaves the flow realisation unchanged.
class PlumeModel {
 public:
  // Throws std::invalid_argument if params fail validate().
  PlumeModel(const PlumeParams& params, std::uint64_t seed);

  // Advance by params.dt_s: flow field first, then the filaments in the new
  // flow. No heap allocation.
  void step();
  // Steps until time_s() has advanced by duration_s (rounded to whole steps).
  void advance(double duration_s);

  double time_s() const { return static_cast<double>(steps_) * params_.dt_s; }
  std::uint64_t step_count() const { return steps_; }

  // Concentration at p_m and depth_m, molecules/cm^3: the filaments' kernel
  // sum with the documented cut-off (Filaments::concentration).
  double concentration(const Eigen::Vector2d& p_m, double depth_m) const {
    return filaments_.concentration(p_m, depth_m);
  }
  // The same at the source depth.
  double concentration(const Eigen::Vector2d& p_m) const { return concentration(p_m, params_.source_depth_m); }
  // True flow at p_m, m/s: bilinear on the grid, clamped outside the area.
  Eigen::Vector2d velocity(const Eigen::Vector2d& p_m) const { return flow_.velocity(p_m); }

  std::size_t filament_count() const { return filaments_.count(); }
  FilamentView filaments() const { return filaments_.view(); }
  FlowGridView flow_grid() const { return flow_.grid(); }
  const FilamentStats& filament_stats() const { return filaments_.stats(); }
  const FlowField& flow() const { return flow_; }
  const PlumeParams& params() const { return params_; }

 private:
  PlumeParams params_;
  FlowField flow_;
  Filaments filaments_;
  std::uint64_t steps_ = 0;
};

}  // namespace plume::world
