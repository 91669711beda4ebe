#pragma once
// A swarm of agents in lock-step, fed their neighbours by the protocol of
// VehicleAgent::set_neighbours (every other agent active in the previous
// period, at its last pose of it, in index = id order), each sampling its
// own world — as the world service does.
#include <algorithm>
#include <array>
#include <deque>
#include <limits>
#include <vector>

#include "tests/vehicles/agent_driver.h"

namespace plume::vehicles::testing {

// A deque: agents are not copyable, and a deque never relocates them.
using Swarm = std::deque<VehicleAgent>;

struct SwarmTrace {
  double min_separation_m = std::numeric_limits<double>::infinity();
  std::vector<std::vector<Pose>> poses;  // per agent, every world step
  int avoiding_periods = 0;
};

template <class SampleFn>
SwarmTrace fly_swarm(Swarm& agents, SampleFn world, int periods,
                     bool feed_neighbours = true) {
  const std::size_t n = agents.size();
  SwarmTrace out;
  out.poses.resize(n);
  std::vector<std::array<Pose, kStepsPerPeriod>> plan(n);
  std::vector<bool> was_active(n, false), active(n, false);
  std::vector<Eigen::Vector2d> last(n), neighbours;
  for (int k = 0; k < periods; ++k) {
    for (std::size_t i = 0; i < n; ++i) last[i] = plan[i][kStepsPerPeriod - 1].p_m;
    for (std::size_t i = 0; i < n; ++i) {
      active[i] = !agents[i].mission_complete();
      if (!active[i]) continue;
      neighbours.clear();
      for (std::size_t o = 0; o < n; ++o) {
        if (o != i && was_active[o]) neighbours.push_back(last[o]);
      }
      if (feed_neighbours) agents[i].set_neighbours(neighbours.data(), static_cast<int>(neighbours.size()));
      agents[i].plan_period(kStepsPerPeriod, kDt, plan[i].data());
      out.avoiding_periods += agents[i].avoiding() ? 1 : 0;
    }
    for (int j = 0; j < kStepsPerPeriod; ++j) {
      for (std::size_t a = 0; a < n; ++a) {
        if (!active[a]) continue;
        out.poses[a].push_back(plan[a][j]);
        for (std::size_t b = a + 1; b < n; ++b) {
          if (active[b]) out.min_separation_m = std::min(out.min_separation_m, (plan[a][j].p_m - plan[b][j].p_m).norm());
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!active[i]) continue;
      std::array<Sample, kStepsPerPeriod> s;
      for (int j = 0; j < kStepsPerPeriod; ++j) s[j] = world(i, plan[i][j]);
      agents[i].absorb(s.data(), kStepsPerPeriod);
      agents[i].clear_events();
    }
    was_active = active;
  }
  return out;
}

}  // namespace plume::vehicles::testing
