#pragma once
// The scorer core (pure: Eigen + the standard library). It is the only place,
// beside the world, that knows the true source. It turns what a vehicle
// declared into the paper's Table I outcomes (section IV):
//   success   — declared within success_radius_m (10 m) of the source by T_max;
//   spurious  — declared farther than that;
//   over_time — no declaration by T_max;
//   search_ended — no declaration: a cooperative declaration ended the
//                  vehicle's search before T_max;
//   lost      — the vehicle was dropped by the world before it declared;
//   rejected  — the scorer refused one of the vehicle's own samples (Score.reason).
// Error bins use closed upper bounds: [0, 2], (2, 5], (5, 10] metres, so an
// error of exactly 2 m counts as "within 2 m" and exactly 10 m is a success.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/confidence.h"
#include "scenarios/lcdp_statistics.h"
#include "scenarios/run_result.h"
#include "scenarios/score.h"
#include "scenarios/swarm_scoring.h"

namespace plume::scenarios {

enum class ErrorBin : std::uint8_t { kWithin2m, kWithin2To5m, kWithin5To10m, kBeyond10m };

// Upper bounds of the bins, metres (paper Table I, columns 5–7).
inline constexpr double kBin2m = 2.0;
inline constexpr double kBin5m = 5.0;
inline constexpr double kBin10m = 10.0;

ErrorBin error_bin(double error_m);

struct ScoringParams {
  Eigen::Vector2d source_m{20.0, 0.0};  // true source position, metres
  // Direction the mean flow goes towards, radians from +x (counter-clockwise).
  // Δx is measured along it (positive = declared down-flow of the source).
  double mean_flow_direction_rad = 0.0;
  double success_radius_m = 10.0;  // paper: "within 10 meters"; also the T_D radius
  double t_max_s = 1000.0;         // mission time limit, seconds of mission time
};

// First mission time a vehicle came within `radius_m` of the source. Fed every
// pose in time order; the run loop calls it once per vehicle per world step.
class ProximityTracker {
 public:
  ProximityTracker(const Eigen::Vector2d& source_m, double radius_m)
      : source_m_(source_m), radius_sq_m2_(radius_m * radius_m) {}
  void observe(double t_s, const Eigen::Vector2d& p_m) {
    if (!first_t_s_ && (p_m - source_m_).squaredNorm() <= radius_sq_m2_) first_t_s_ = t_s;
  }
  const std::optional<double>& first_t_s() const { return first_t_s_; }

 private:
  Eigen::Vector2d source_m_;
  double radius_sq_m2_;
  std::optional<double> first_t_s_;
};

// One declaration as the scorer sees it (times are mission time, seconds
// since the vehicles left home).
struct DeclarationInput {
  double t_s = 0.0;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  std::uint32_t lcdps = 0;  // LCDPs the vehicle had recorded when it declared
};

// What one vehicle did with one declarator in one run.
struct DeclaratorInput {
  std::optional<DeclarationInput> first_declaration;  // the declarator's first, if any
  std::optional<double> first_near_source_t_s;        // ProximityTracker::first_t_s()
  std::uint32_t lcdps_at_end = 0;                     // LCDPs recorded by the end of the mission
  bool lost = false;                                  // dropped by the world
  // The vehicle's search was over before T_max (VehicleRunResult::search_over_t_s):
  // without a declaration of this declarator, a cooperative one ended it.
  bool search_over_before_t_max = false;
  std::optional<std::string> rejected_reason;         // the scorer refused one of its samples
  LcdpStatistics lcdp_stats;                          // of the LCDPs up to the declaration (or the end)
};

Score score_declarator(const ScoringParams& params, std::uint32_t run, std::uint64_t seed,
                       std::string vehicle, std::string declarator, const DeclaratorInput& input);

// The summary fields of the issue (Table I, one row). Rates and bins count
// successful declarations; means are over successes (null when there are none).
struct Summary {
  std::uint32_t runs = 0;  // scored (run, vehicle) pairs
  std::uint32_t success = 0;
  double success_rate = 0.0;  // success / runs, in [0, 1]
  std::uint32_t spurious = 0;
  std::uint32_t over_time = 0;
  std::uint32_t lost = 0;
  std::uint32_t rejected = 0;  // vehicles refused for an invalid sample of their own
  std::uint32_t search_ended = 0;  // no declaration: a cooperative declaration ended the search
  std::optional<double> mean_dx_m, mean_dy_m, mean_error_m;
  std::uint32_t within_2m = 0, within_2_5m = 0, within_5_10m = 0;
  std::optional<double> mean_time_to_declare_s;  // T̄_D (paper, section IV: from first within 10 m), over successes that had come that close
  std::optional<double> mean_t_from_home_s;      // declaration time from leaving home, over successes
  LcdpStatistics lcdps;                          // summed over every score (not only successes)
  // 95 % intervals (confidence.h): Wilson for the success rate (of runs) and
  // the bins' shares (of successes), Student t for every mean.
  std::optional<Interval> success_rate_ci95;
  std::optional<Interval> within_2m_share_ci95, within_2_5m_share_ci95, within_5_10m_share_ci95;
  std::optional<Interval> mean_dx_m_ci95, mean_dy_m_ci95, mean_error_m_ci95;
  std::optional<Interval> mean_time_to_declare_s_ci95, mean_t_from_home_s_ci95;
  // The mean time between LCDPs (lcdps.interval_sum_s / lcdps.intervals()),
  // its interval with the runs as clusters (RatioAccumulator).
  std::optional<Interval> lcdp_mean_interval_s_ci95;
};

Summary summarize(const std::vector<const Score*>& scores);

// Summaries per declarator (over all vehicles) and per (vehicle, declarator),
// in first-seen order, so output is stable.
// With several vehicles, also the swarm's summaries (swarm_scoring.h):
// kAllDeclarators first, then per declarator.
struct GroupedSummary {
  std::vector<std::pair<std::string, Summary>> by_declarator;
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, Summary>>>> by_vehicle;
  std::vector<SwarmRunScore> swarm_runs;                    // score_swarm_runs(); empty with one vehicle
  std::vector<std::pair<std::string, SwarmSummary>> swarm;  // empty with one vehicle
};

// `min_separation_m`: the swarm's separation-loss threshold (SwarmSummary).
GroupedSummary summarize_grouped(const std::vector<Score>& scores,
                                 double min_separation_m = kDefaultMinSeparationM);

// Scores every (vehicle, declarator) of one run, in the run's vehicle order and
// each vehicle's declarator order. Only a declarator's first declaration counts
// (the paper deactivates a declarator once it has declared).
std::vector<Score> score_run(const ScoringParams& params, const RunResult& run);

}  // namespace plume::scenarios
