#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "world/plume_params.h"

namespace plume::world {

// What a fixed probe on the mean-flow line sees of the plume, the figures of
// Farrell et al. 2002's Fig. 6-8 kind by which world/README.md compares this
// model with pompy: intermittency, encounters and the time-mean width.
struct PlumeStatisticsOptions {
  double spin_up_s = 60.0;    // plume time before measuring starts
  double horizon_s = 600.0;   // measured plume time
  std::vector<double> downstream_m{20.0, 50.0};  // probes on the mean-flow line, m from the source
  std::optional<double> depth_m;                  // probe depth; none = the source depth
  double threshold_per_cm3 = 100.0;               // "above threshold" = detected (instrument default)
  double profile_period_s = 0.1;                  // cross-flow profile every this much plume time
  double profile_half_span_m = 40.0;              // profile from -span to +span across the mean flow
  double profile_spacing_m = 2.0;
};

struct ProbeStatistics {
  double downstream_m = 0.0;
  // Share of world steps with the concentration above threshold.
  double intermittency = 0.0;
  // Separate passages above threshold (rising edges between steps).
  std::uint64_t encounters = 0;
  double encounters_per_min = 0.0;
  // Centroid and std (the plume's mean width) of the time-mean concentration
  // across the mean flow at this distance, m (left of the flow positive).
  double centroid_m = 0.0;
  double width_m = 0.0;
};

struct PlumeStatistics {
  std::vector<ProbeStatistics> probes;  // in the order of options.downstream_m
  double mean_filaments = 0.0;          // live filaments, mean over the steps measured
  std::uint64_t steps = 0;
};

// Runs PlumeModel(params, seed) for spin_up_s + horizon_s and measures every
// probe at every step (intermittency, encounters) and every profile_period_s
// (profiles). Throws std::invalid_argument for options out of range.
PlumeStatistics measure_plume_statistics(const PlumeParams& params, std::uint64_t seed,
                                         const PlumeStatisticsOptions& options);

}  // namespace plume::world
