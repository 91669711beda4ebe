#pragma once
// What the scorer says about one (run, vehicle, declarator): its outcome and,
// for a declaration, where and when — one line of runs.jsonl. The per-
// declarator summaries (scoring.h) and the swarm's (swarm_scoring.h) are both
// computed from these records alone.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "scenarios/lcdp_statistics.h"

namespace plume::scenarios {

// kRejected: the scorer refused one of the vehicle's own samples (an
// impossible value: README "Security"); nothing of that vehicle counts.
// kSearchEnded: no declaration, because a cooperative declaration ended the
// vehicle's search before T_max (cooperation.declaration_ends_search) — not a
// failure by T_max, so not kOverTime.
enum class Outcome : std::uint8_t { kSuccess, kSpurious, kOverTime, kLost, kRejected, kSearchEnded };

std::string_view to_string(Outcome outcome);
std::optional<Outcome> outcome_from_string(std::string_view text);

// One line of runs.jsonl: a (run, vehicle, declarator) outcome.
struct Score {
  std::uint32_t run = 0;
  std::uint64_t seed = 0;
  std::string vehicle;
  std::string declarator;
  Outcome outcome = Outcome::kOverTime;
  std::optional<double> x_m, y_m, t_s;  // the declaration (absent if none)
  std::optional<double> error_m;        // |declared − source|
  std::optional<double> dx_m, dy_m;     // declared − source in the mean-flow frame
  // T_D, the paper's time cost (section IV): t_s − the first time within 10 m
  // of the source; absent if the vehicle had not been that close.
  std::optional<double> t_d_s;
  std::optional<double> t_from_home_s;  // t_s − the time the vehicle left home (mission time 0)
  // The vehicle's, whatever the declarator (the same in its every line):
  std::optional<double> near_source_t_s;      // first mission time within 10 m of the source
  std::optional<double> closest_neighbour_m;  // closest approach to another vehicle (closest_approach.h)
  std::uint32_t lcdps = 0;              // LCDPs recorded by the declaration (or the end)
  LcdpStatistics lcdp_stats;            // of those LCDPs
  std::optional<std::string> reason;    // kRejected: which sample, field and value

  bool operator==(const Score& other) const;
};

}  // namespace plume::scenarios
