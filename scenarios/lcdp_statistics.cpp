#include "scenarios/lcdp_statistics.h"

#include <algorithm>

namespace plume::scenarios {

std::uint32_t LcdpStatistics::intervals() const {
  std::uint32_t n = 0;
  for (std::uint32_t c : interval_bins) n += c;
  return n;
}

void LcdpStatistics::add(const LcdpStatistics& other) {
  for (std::size_t i = 0; i < kContactOrigins; ++i) contact_origin[i] += other.contact_origin[i];
  for (std::size_t i = 0; i < kLcdpIntervalBins; ++i) interval_bins[i] += other.interval_bins[i];
  interval_sum_s += other.interval_sum_s;
}

std::size_t lcdp_interval_bin(double interval_s) {
  return static_cast<std::size_t>(
      std::upper_bound(kLcdpIntervalEdges_s.begin(), kLcdpIntervalEdges_s.end(), interval_s) -
      kLcdpIntervalEdges_s.begin());
}

LcdpStatistics lcdp_statistics(const std::vector<LcdpRecord>& lcdps, double up_to_t_s) {
  LcdpStatistics s;
  const LcdpRecord* previous = nullptr;
  for (const LcdpRecord& l : lcdps) {
    if (l.t_s > up_to_t_s) break;
    ++s.contact_origin[std::min<std::size_t>(l.contact_leaf, kContactOrigins - 1)];
    if (previous) {
      const double dt_s = l.t_s - previous->t_s;
      ++s.interval_bins[lcdp_interval_bin(dt_s)];
      s.interval_sum_s += dt_s;
    }
    previous = &l;
  }
  return s;
}

}  // namespace plume::scenarios
