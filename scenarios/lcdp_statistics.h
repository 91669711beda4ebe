#pragma once
// How a declarator's LCDPs came about (pure: the standard library only):
// for the LCDPs a vehicle had recorded by a declarator's declaration (or the
// end of the mission), where each Maintain-Plume episode that ended in one
// began — in Find-Plume or on cloverleaf leaf 1, 2 or 3 (Fig. 2b; section III
// expects leaf 3 once the vehicle has overshot the source) — and the time
// from each LCDP to the next (near the source, one cloverleaf cycle). Counts
// add up over runs, so a summary is the sum of its scores.

#include <array>
#include <cstdint>
#include <vector>

#include "scenarios/run_result.h"

namespace plume::scenarios {

// Upper edges of the interval bins, seconds; the last bin is open.
inline constexpr std::array<double, 8> kLcdpIntervalEdges_s{2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 45.0, 60.0};
inline constexpr std::size_t kLcdpIntervalBins = kLcdpIntervalEdges_s.size() + 1;
inline constexpr std::size_t kContactOrigins = 4;  // 0 Find-Plume, 1..3 cloverleaf leaf

struct LcdpStatistics {
  std::array<std::uint32_t, kContactOrigins> contact_origin{};  // LCDPs by Lcdp::contact_leaf
  std::array<std::uint32_t, kLcdpIntervalBins> interval_bins{};  // [0, 2), [2, 5), ..., [60, inf) s
  double interval_sum_s = 0.0;

  std::uint32_t intervals() const;
  void add(const LcdpStatistics& other);
  bool operator==(const LcdpStatistics& o) const {
    return contact_origin == o.contact_origin && interval_bins == o.interval_bins &&
           interval_sum_s == o.interval_sum_s;
  }
};

std::size_t lcdp_interval_bin(double interval_s);

// The LCDPs with t_s <= up_to_t_s (in time order, as recorded).
LcdpStatistics lcdp_statistics(const std::vector<LcdpRecord>& lcdps, double up_to_t_s);

}  // namespace plume::scenarios
