#pragma once
// Compares two RunResults field by field, so a failure says where they part.

#include <gtest/gtest.h>

#include <algorithm>

#include "scenarios/run_result.h"

namespace plume::scenarios::testing {

inline void expect_same_run(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.end_t_s, b.end_t_s);
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (std::size_t k = 0; k < a.vehicles.size(); ++k) {
    const auto& x = a.vehicles[k];
    const auto& y = b.vehicles[k];
    SCOPED_TRACE("vehicle " + x.id);
    EXPECT_EQ(x.end_t_s, y.end_t_s);
    EXPECT_EQ(x.search_over_t_s, y.search_over_t_s);
    EXPECT_EQ(x.first_near_source_t_s, y.first_near_source_t_s);
    EXPECT_EQ(x.mission_complete, y.mission_complete);
    EXPECT_EQ(x.lost, y.lost);
    EXPECT_EQ(x.declarations.size(), y.declarations.size());
    EXPECT_TRUE(x.declarations == y.declarations);
    EXPECT_EQ(x.lcdps.size(), y.lcdps.size());
    EXPECT_TRUE(x.lcdps == y.lcdps);
    EXPECT_EQ(x.trace.size(), y.trace.size());
    for (std::size_t j = 0; j < std::min(x.trace.size(), y.trace.size()); ++j) {
      if (!(x.trace[j] == y.trace[j])) {
        ADD_FAILURE() << "traces part at point " << j << ": t " << x.trace[j].t_s << " vs " << y.trace[j].t_s;
        break;
      }
    }
  }
  EXPECT_TRUE(a == b);
}

}  // namespace plume::scenarios::testing
