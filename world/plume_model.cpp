#include "world/plume_model.h"

#include <cmath>

#include "world/random.h"

namespace plume::world {
namespace {

const PlumeParams& validated(const PlumeParams& params) {
  validate(params);
  return params;
}

}  // namespace

PlumeModel::PlumeModel(const PlumeParams& params, std::uint64_t seed)
    : params_(validated(params)),
      flow_(params.flow, params.area, derive_seed(seed, "flow")),
      filaments_(params.filaments, params.area, params.source_m, params.source_depth_m, derive_seed(seed, "filaments")) {}

void PlumeModel::step() {
  const double t_s = time_s();
  flow_.step(params_.dt_s);
  filaments_.step(flow_, t_s, params_.dt_s);
  ++steps_;
}

void PlumeModel::advance(double duration_s) {
  const auto n = static_cast<std::uint64_t>(std::llround(duration_s / params_.dt_s));
  for (std::uint64_t k = 0; k < n; ++k) step();
}

}  // namespace plume::world
