#include "world/period.h"

namespace plume::world {

void sample_vehicles(const PlumeModel& model, PeriodVehicle* vehicles, std::size_t count, int step) {
  const double t_s = model.time_s();
  for (std::size_t i = 0; i < count; ++i) {
    PeriodVehicle& v = vehicles[i];
    const Eigen::Vector2d& p_m = v.track_m[track_index(v.track_size, step)];
    v.samples_out[step] = {t_s, v.instrument->sample(model, p_m)};
  }
}

void advance_period(PlumeModel& model, int steps_per_period, PeriodVehicle* vehicles, std::size_t count) {
  advance_period(model, steps_per_period, vehicles, count, [](const PlumeModel&) {});
}

}  // namespace plume::world
