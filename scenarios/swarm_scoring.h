#pragma once
// Scoring a swarm: per run, all the declarations of every vehicle taken
// together — the first declaration, the best and the mean error, and a
// consensus point (the geometric median of the declared points) with its
// error — per declarator and over all declarators, with the run's closest
// approach between vehicles; then aggregated over the runs.
//
// One clock: every time is mission time, on the two origins the per-vehicle
// rows use — from leaving home (the vehicles' t_from_home_s) and from the
// first time a vehicle of the swarm came within 10 m of the source (the
// paper's T_D, section IV, taken for the swarm as a whole). Pure (Eigen + the standard library), computed from the
// runs.jsonl scores alone, so a resumed or merged batch gets the same numbers.
//
// A declaration counts when the scorer placed it (outcome success or
// spurious: made by T_max); over-time and lost vehicles contribute none.
// The consensus is computed on the declarations' error vectors (dx_m, dy_m),
// i.e. relative to the source in the mean-flow frame; the geometric median
// commutes with translations and rotations, so its norm is the error of the
// consensus of the declared points themselves.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/confidence.h"
#include "scenarios/score.h"

namespace plume::scenarios {

// Weiszfeld's iteration: deterministic start (the centroid), stop when a step
// moves less than the tolerance or after the iteration cap.
inline constexpr int kWeiszfeldMaxIterations = 1000;
inline constexpr double kWeiszfeldToleranceM = 1e-10;

// The point minimising the sum of Euclidean distances to `points` (non-empty).
// A data point x_j is returned exactly when it is the median, i.e. when
// |Σ_{i≠j} (x_i − x_j)/|x_i − x_j|| < its multiplicity (Vardi & Zhang 2000;
// with a 1e-12 margin against rounding);
// otherwise Weiszfeld's iteration
//   y ← Σ x_i/|x_i − y| / Σ 1/|x_i − y|
// from the centroid, which then converges to the unique median. Where the
// median is not unique (all points collinear and an even number of them in
// the middle) it returns the fixed point reached from the centroid — for two
// points, their midpoint.
Eigen::Vector2d geometric_median(const std::vector<Eigen::Vector2d>& points);

// Name of the group that pools every declarator.
inline constexpr const char* kAllDeclarators = "all_declarators";

// Vehicles closer than this in the plane count as a separation loss (the
// avoidance layer's default min_separation_m).
inline constexpr double kDefaultMinSeparationM = 5.0;

// The swarm in one run, for one declarator (or all of them).
struct SwarmRunScore {
  std::uint32_t run = 0;
  std::uint64_t seed = 0;
  std::string declarator;          // a declarator's name, or kAllDeclarators
  std::uint32_t declarations = 0;  // counted declarations, over all vehicles
  std::optional<double> first_from_home_s;        // earliest declaration, from leaving home (mission time)
  std::optional<double> near_source_t_s;          // first time any vehicle was within 10 m of the source
  // T_D of the swarm: first_from_home_s − near_source_t_s (absent if no
  // vehicle had come that close by then).
  std::optional<double> first_t_d_s;
  std::optional<double> first_error_m;            // |declared − source| of the earliest declaration
  std::optional<double> best_error_m;             // smallest |declared − source|
  std::optional<double> mean_error_m;             // mean |declared − source|
  std::optional<Eigen::Vector2d> consensus_d_m;   // geometric median of (dx_m, dy_m)
  std::optional<double> consensus_error_m;        // |consensus_d_m|
  std::optional<double> closest_approach_m;       // smallest distance between two vehicles in the run
};

// One SwarmRunScore per run and group (kAllDeclarators first, then the
// declarators in first-seen order), runs in first-seen order.
std::vector<SwarmRunScore> score_swarm_runs(const std::vector<Score>& scores);

// Over runs: rates are of all runs; means are over runs with at least one
// declaration (null without any).
struct SwarmSummary {
  std::uint32_t runs = 0;
  std::uint32_t runs_declared = 0;  // runs with at least one declaration
  std::uint32_t declarations = 0;
  std::uint32_t consensus_success = 0;  // consensus error <= success_radius_m
  double consensus_success_rate = 0.0;
  std::uint32_t best_success = 0;       // best error <= success_radius_m
  double best_success_rate = 0.0;
  std::uint32_t first_success = 0;      // the earliest declaration within success_radius_m
  double first_success_rate = 0.0;
  std::optional<double> mean_consensus_error_m, mean_best_error_m, mean_error_m, mean_first_error_m;
  std::optional<double> mean_first_from_home_s;  // over runs with a declaration
  std::optional<double> mean_first_t_d_s;        // over runs with a declaration and a T_D
  // Separation, over the runs with two vehicles sharing a world step:
  double min_separation_m = kDefaultMinSeparationM;
  std::uint32_t runs_with_closest_approach = 0;
  std::optional<double> min_closest_approach_m, mean_closest_approach_m;
  std::uint32_t runs_below_min_separation = 0;  // closest approach < min_separation_m
  double below_min_separation_rate = 0.0;       // of runs_with_closest_approach
  // 95 % intervals (confidence.h): Wilson for the rates, Student t for the means.
  std::optional<Interval> consensus_success_rate_ci95, best_success_rate_ci95, below_min_separation_rate_ci95;
  std::optional<Interval> first_success_rate_ci95, mean_first_error_m_ci95;
  std::optional<Interval> mean_consensus_error_m_ci95, mean_best_error_m_ci95, mean_error_m_ci95;
  std::optional<Interval> mean_first_from_home_s_ci95, mean_first_t_d_s_ci95, mean_closest_approach_m_ci95;
};

// Groups as score_swarm_runs(); success within `success_radius_m` (10 m).
std::vector<std::pair<std::string, SwarmSummary>> summarize_swarm(const std::vector<SwarmRunScore>& runs,
                                                                  double success_radius_m = 10.0,
                                                                  double min_separation_m = kDefaultMinSeparationM);

}  // namespace plume::scenarios
