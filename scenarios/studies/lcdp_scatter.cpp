// Where a swarm vehicle's own LCDPs scatter, and what it was doing then
// (README "Swarm", "Coordinated search"). For every vehicle-run it replays a
// scenario run on the direct loop with traces, and for each own LCDP i ≥ 1
// farther than ε from LCDP i−1 (a break of SIZ_T's run of consecutive LCDPs)
// it classifies the interval (t_{i−1}, t_i] by what happened in it, first
// match wins:
//   neighbour  another vehicle within `near_m` of this one (avoidance engages
//              at 20 m; at 10 m it has acted);
//   contested  another vehicle recorded an LCDP within `contest_m` of
//              LCDP i−1 during the interval or the cloverleaf before it;
//   find       the vehicle flew Find-Plume (its cloverleafs ran out);
//   plume      none of these (the plume moved).
// Output: one CSV line per break (stdout) and a summary per outcome of SIZ_T
// (stderr). Usage:
//   study_lcdp_scatter SCENARIO FIRST_RUN RUNS [JOBS [MASTER_SEED]]
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/scenario_loader.h"
#include "scenarios/single_run.h"

namespace {

using plume::scenarios::RunResult;
using plume::scenarios::VehicleRunResult;

constexpr double kEpsilonM = 6.0;     // SIZ_T's ε
constexpr double kNearM = 10.0;       // a neighbour this near: avoidance acted
constexpr double kContestM = 10.0;    // a neighbour's LCDP this near LCDP i−1
constexpr double kCloverleafS = 84.0; // one cloverleaf (vehicles/README.md)
constexpr double kSuccessM = 10.0;

struct Tally {
  int vehicles = 0, lcdps = 0, near_source_lcdps = 0, breaks = 0;
  std::map<std::string, int> by_cause, by_cause_near;
  double in_clusters = 0;  // LCDPs within ε/2 of the source-most cluster centre
};

bool succeeded(const VehicleRunResult& v, const std::string& declarator, const Eigen::Vector2d& source) {
  for (const auto& d : v.declarations)
    if (d.declarator == declarator) return (d.p_m - source).norm() <= kSuccessM;
  return false;
}

// Trace index of mission time t (one point per world step from t = 0).
std::size_t at(const VehicleRunResult& v, double t_s) {
  const auto it = std::lower_bound(v.trace.begin(), v.trace.end(), t_s,
                                   [](const auto& p, double t) { return p.t_s < t; });
  return static_cast<std::size_t>(it - v.trace.begin());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s SCENARIO FIRST_RUN RUNS [JOBS [MASTER_SEED]]\n", argv[0]);
    return 2;
  }
  plume::scenarios::Scenario scenario = plume::scenarios::load_scenario_file(argv[1]);
  if (argc > 5) scenario.master_seed = std::strtoull(argv[5], nullptr, 10);
  const unsigned first = static_cast<unsigned>(std::atoi(argv[2]));
  const unsigned runs = static_cast<unsigned>(std::atoi(argv[3]));
  const int jobs = argc > 4 ? std::max(1, std::atoi(argv[4])) : 2;
  const Eigen::Vector2d source = scenario.world.source_m;

  std::vector<RunResult> results(runs);
  std::atomic<unsigned> next{0};
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) {
    pool.emplace_back([&] {
      for (unsigned k; (k = next++) < runs;) {
        const unsigned run = first + k;
        results[k] = plume::scenarios::run_single(scenario, run, plume::scenarios::run_seed_for(scenario, run),
                                                  plume::scenarios::RunOptions{true});
      }
    });
  }
  for (auto& t : pool) t.join();

  std::printf("run,vehicle,siz_t_ok,i,t_s,x_m,y_m,from_source_m,jump_m,cause,leaf,gap_s\n");
  std::array<Tally, 2> tally;  // [0] SIZ_T failed, [1] succeeded
  for (const RunResult& r : results) {
    for (std::size_t a = 0; a < r.vehicles.size(); ++a) {
      const VehicleRunResult& v = r.vehicles[a];
      const bool ok = succeeded(v, "siz_t", source);
      Tally& t = tally[ok ? 1 : 0];
      ++t.vehicles;
      // Only LCDPs before SIZ_T declared (or all, when it never did).
      double until_s = 1e300;
      for (const auto& d : v.declarations)
        if (d.declarator == "siz_t") until_s = d.t_s;
      for (std::size_t i = 0; i < v.lcdps.size() && v.lcdps[i].t_s <= until_s; ++i) {
        ++t.lcdps;
        const bool near_source = (v.lcdps[i].p_m - source).norm() <= 15.0;
        t.near_source_lcdps += near_source ? 1 : 0;
        if (i == 0) continue;
        const auto& prev = v.lcdps[i - 1];
        const auto& cur = v.lcdps[i];
        const double jump_m = (cur.p_m - prev.p_m).norm();
        if (jump_m <= kEpsilonM) continue;
        ++t.breaks;
        std::string cause = "plume";
        const std::size_t i0 = at(v, prev.t_s), i1 = at(v, cur.t_s);
        double nearest_m = 1e300;
        bool find = false;
        for (std::size_t k = i0; k < i1 && k < v.trace.size(); ++k) {
          find = find || v.trace[k].mode == 0;
          for (std::size_t b = 0; b < r.vehicles.size(); ++b) {
            if (b == a || k >= r.vehicles[b].trace.size()) continue;
            const auto& o = r.vehicles[b].trace[k];
            if (o.t_s != v.trace[k].t_s) continue;
            nearest_m = std::min(nearest_m, (o.p_m - v.trace[k].p_m).norm());
          }
        }
        bool contested = false;
        for (std::size_t b = 0; b < r.vehicles.size(); ++b) {
          if (b == a) continue;
          for (const auto& l : r.vehicles[b].lcdps)
            contested = contested || (l.t_s >= prev.t_s - kCloverleafS && l.t_s <= cur.t_s &&
                                      (l.p_m - prev.p_m).norm() <= kContestM);
        }
        if (nearest_m <= kNearM) cause = "neighbour";
        else if (contested) cause = "contested";
        else if (find) cause = "find";
        ++t.by_cause[cause];
        if (near_source) ++t.by_cause_near[cause];
        std::printf("%u,%s,%d,%zu,%.2f,%.2f,%.2f,%.2f,%.2f,%s,%d,%.2f\n", r.run_index, v.id.c_str(), ok ? 1 : 0, i,
                    cur.t_s, cur.p_m.x(), cur.p_m.y(), (cur.p_m - source).norm(), jump_m, cause.c_str(),
                    cur.contact_leaf, cur.t_s - prev.t_s);
      }
    }
  }
  for (int k = 0; k < 2; ++k) {
    const Tally& t = tally[k];
    std::fprintf(stderr, "SIZ_T %s: %d vehicle-runs, %d LCDPs (%d within 15 m of the source), %d breaks > %.0f m\n",
                 k ? "succeeded" : "failed", t.vehicles, t.lcdps, t.near_source_lcdps, t.breaks, kEpsilonM);
    for (const auto& [cause, n] : t.by_cause) {
      const auto it = t.by_cause_near.find(cause);
      std::fprintf(stderr, "  %-10s %5d (%d of them at an LCDP within 15 m of the source)\n", cause.c_str(), n,
                   it == t.by_cause_near.end() ? 0 : it->second);
    }
  }
  return 0;
}
