#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "world/plume_model.h"
#include "world/plume_params.h"
#include "world/random.h"

namespace plume::world {

struct InstrumentReading {
  double concentration = 0.0;  // molecules/cm^3, noise-free
  bool detected = false;       // concentration > threshold
  Eigen::Vector2d flow_measured_mps = Eigen::Vector2d::Zero();  // true flow + white Gaussian noise
};

// One vehicle's chemical sensor and flow meter, carried at a fixed depth
// (the vehicles move in the horizontal plane). Its noise stream is its own,
// seeded from (run seed, vehicle id) by the caller
// (derive_seed(run_seed, vehicle_id)), so a vehicle's readings do not depend
// on the order in which vehicles are sampled or on how many there are.
class Instrument {
 public:
  // depth_m: positive down; none = at the source depth of the plume sampled.
  // Throws std::invalid_argument if params fail validate() or the depth is
  // not finite.
  Instrument(const InstrumentParams& params, std::uint64_t seed, std::optional<double> depth_m = std::nullopt);

  // Reads the plume at (p_m, depth).
  InstrumentReading sample(const PlumeModel& model, const Eigen::Vector2d& p_m);

  const InstrumentParams& params() const { return params_; }
  const std::optional<double>& depth_m() const { return depth_m_; }

 private:
  InstrumentParams params_;
  std::optional<double> depth_m_;
  Rng rng_;
};

}  // namespace plume::world
