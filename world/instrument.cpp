#include "world/instrument.h"

#include <cmath>
#include <stdexcept>

namespace plume::world {
namespace {

const InstrumentParams& validated(const InstrumentParams& params) {
  validate(params);
  return params;
}

const std::optional<double>& finite(const std::optional<double>& depth_m) {
  if (depth_m && !std::isfinite(*depth_m)) throw std::invalid_argument("instrument depth_m must be finite");
  return depth_m;
}

}  // namespace

Instrument::Instrument(const InstrumentParams& params, std::uint64_t seed, std::optional<double> depth_m)
    : params_(validated(params)), depth_m_(finite(depth_m)), rng_(seed) {}

InstrumentReading Instrument::sample(const PlumeModel& model, const Eigen::Vector2d& p_m) {
  InstrumentReading r;
  r.concentration = model.concentration(p_m, depth_m_ ? *depth_m_ : model.params().source_depth_m);
  r.detected = r.concentration > params_.threshold_per_cm3;
  const double sigma = params_.flow_noise_std_mps;
  const double nx = rng_.normal();
  const double ny = rng_.normal();
  r.flow_measured_mps = model.velocity(p_m) + sigma * Eigen::Vector2d(nx, ny);
  return r;
}

}  // namespace plume::world
