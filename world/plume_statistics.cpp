#include "world/plume_statistics.h"

#include <cmath>
#include <stdexcept>

#include "world/plume_model.h"

namespace plume::world {

PlumeStatistics measure_plume_statistics(const PlumeParams& params, std::uint64_t seed,
                                         const PlumeStatisticsOptions& options) {
  const PlumeStatisticsOptions& o = options;
  if (!(o.spin_up_s >= 0.0) || !(o.horizon_s > 0.0) || !(o.profile_period_s > 0.0) || !(o.profile_spacing_m > 0.0) ||
      !(o.profile_half_span_m >= 0.0) || !(o.threshold_per_cm3 > 0.0) || (o.depth_m && !std::isfinite(*o.depth_m))) {
    throw std::invalid_argument(
        "plume statistics: spin_up_s >= 0, horizon_s, profile_period_s, profile_spacing_m, threshold_per_cm3 > 0, "
        "profile_half_span_m >= 0 and a finite depth_m expected");
  }
  PlumeModel model(params, seed);
  model.advance(o.spin_up_s);
  const double depth_m = o.depth_m ? *o.depth_m : params.source_depth_m;
  const Eigen::Vector2d along = params.flow.mean_mps.normalized();
  const Eigen::Vector2d across(-along.y(), along.x());
  const auto n_cross = static_cast<std::size_t>(std::floor(2.0 * o.profile_half_span_m / o.profile_spacing_m)) + 1;
  auto cross_m = [&](std::size_t k) { return -o.profile_half_span_m + o.profile_spacing_m * static_cast<double>(k); };

  const std::size_t n_probes = o.downstream_m.size();
  std::vector<std::uint64_t> above(n_probes, 0);
  std::vector<std::uint64_t> rises(n_probes, 0);
  std::vector<char> was_above(n_probes, 0);
  std::vector<double> profile(n_probes * n_cross, 0.0);
  const auto steps = static_cast<std::uint64_t>(std::llround(o.horizon_s / params.dt_s));
  const auto profile_every = std::max<std::uint64_t>(1, std::llround(o.profile_period_s / params.dt_s));
  double filaments = 0.0;
  for (std::uint64_t s = 0; s < steps; ++s) {
    model.step();
    filaments += static_cast<double>(model.filament_count());
    for (std::size_t p = 0; p < n_probes; ++p) {
      const Eigen::Vector2d centre = params.source_m + o.downstream_m[p] * along;
      const bool now = model.concentration(centre, depth_m) > o.threshold_per_cm3;
      above[p] += now;
      rises[p] += now && !was_above[p];
      was_above[p] = now;
      if ((s + 1) % profile_every != 0) continue;
      for (std::size_t k = 0; k < n_cross; ++k) {
        profile[p * n_cross + k] += model.concentration(centre + cross_m(k) * across, depth_m);
      }
    }
  }

  PlumeStatistics out;
  out.steps = steps;
  out.mean_filaments = filaments / static_cast<double>(steps);
  const double minutes = static_cast<double>(steps) * params.dt_s / 60.0;
  for (std::size_t p = 0; p < n_probes; ++p) {
    ProbeStatistics st;
    st.downstream_m = o.downstream_m[p];
    st.intermittency = static_cast<double>(above[p]) / static_cast<double>(steps);
    st.encounters = rises[p];
    st.encounters_per_min = static_cast<double>(rises[p]) / minutes;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (std::size_t k = 0; k < n_cross; ++k) {
      const double c = profile[p * n_cross + k];
      s0 += c;
      s1 += c * cross_m(k);
      s2 += c * cross_m(k) * cross_m(k);
    }
    if (s0 > 0.0) {
      st.centroid_m = s1 / s0;
      st.width_m = std::sqrt(std::max(0.0, s2 / s0 - st.centroid_m * st.centroid_m));
    }
    out.probes.push_back(st);
  }
  return out;
}

}  // namespace plume::world
