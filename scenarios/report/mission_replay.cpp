#include "scenarios/report/mission_replay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scenarios/report/trace_reader.h"
#include "scenarios/results_files.h"
#include "scenarios/single_run.h"
#include "world/run_seeds.h"

namespace plume::scenarios::report {

namespace {

// The results files print positions to 1e-4 m and times to 1e-2 s; a replay
// that agrees within these tolerances is the same run.
constexpr double kPositionTolerance_m = 1e-3;
constexpr double kTimeTolerance_s = 1e-6 + 0.005;

std::string describe(const std::string& vehicle, const std::string& declarator) {
  return vehicle + "/" + declarator;
}

void check_declarations(const std::vector<Score>& scores, std::uint32_t run_index, const RunResult& replay,
                        std::vector<std::string>& warnings) {
  for (const Score& s : scores) {
    if (s.run != run_index) continue;
    const DeclarationRecord* found = nullptr;
    for (const VehicleRunResult& v : replay.vehicles) {
      if (v.id != s.vehicle) continue;
      for (const DeclarationRecord& d : v.declarations) {
        if (d.declarator == s.declarator) {
          found = &d;
          break;
        }
      }
    }
    const bool recorded = s.t_s.has_value() && s.x_m && s.y_m;
    bool same = recorded == (found != nullptr);
    if (same && found) {
      same = std::fabs(found->t_s - *s.t_s) <= kTimeTolerance_s &&
             std::fabs(found->p_m.x() - *s.x_m) <= kPositionTolerance_m &&
             std::fabs(found->p_m.y() - *s.y_m) <= kPositionTolerance_m;
    }
    if (!same) {
      warnings.push_back("run " + std::to_string(run_index) + ", " + describe(s.vehicle, s.declarator) +
                         ": the replay's declaration differs from runs.jsonl (was the folder written by "
                         "another version of plume?)");
    }
  }
}

}  // namespace

PlumeSnapshot snapshot_of(const world::PlumeModel& plume, double mission_t_s, double threshold_per_cm3,
                          double depth_m) {
  PlumeSnapshot s;
  s.mission_t_s = mission_t_s;
  s.depth_m = depth_m;
  const world::FilamentView f = plume.filaments();
  for (std::size_t i = 0; i < f.count; ++i) {
    // A filament more than kSliceHalfWidthRadii radii above or below the
    // slice adds less than exp(-4.5) of its peak there: not drawn, even when
    // its neighbours make the slice above threshold at its (x, y).
    const double dz_m = f.depth_m[i] - depth_m;
    if (dz_m * dz_m > kSliceHalfWidthRadii * kSliceHalfWidthRadii * f.r_sq_m2[i]) continue;
    const Eigen::Vector2d p(f.x_m[i], f.y_m[i]);
    const double c = plume.concentration(p, depth_m);
    if (!(c > threshold_per_cm3)) continue;
    // Gaussian kernel c exp(-r^2 / (2 R^2)) = threshold at this r.
    const double r_m = std::sqrt(f.r_sq_m2[i]) * std::sqrt(2.0 * std::log(c / threshold_per_cm3));
    s.filaments.push_back({p, r_m, c});
  }
  // Weakest first, so the densest parts of the plume are drawn on top.
  std::stable_sort(s.filaments.begin(), s.filaments.end(), [](const FilamentDot& a, const FilamentDot& b) {
    return a.concentration_per_cm3 < b.concentration_per_cm3;
  });
  const world::FlowGridView g = plume.flow_grid();
  for (std::size_t j = 0; j < g.ny; ++j) {
    for (std::size_t i = 0; i < g.nx; ++i) s.flow.push_back({g.node_m(i, j), {g.u(i, j), g.v(i, j)}});
  }
  return s;
}

std::vector<PlumeSnapshot> plume_snapshots(const Scenario& scenario, std::uint64_t run_seed,
                                           const std::vector<double>& mission_times_s) {
  world::PlumeModel plume(scenario.world, world::plume_seed_for(run_seed));
  const std::uint64_t spin = spin_up_steps(scenario);
  const double dt_s = scenario.world.dt_s;
  // The slice the (first) vehicle samples: its instrument depth, by default the source's.
  const double depth_m = !scenario.vehicles.empty() && scenario.vehicles.front().depth_m
                             ? *scenario.vehicles.front().depth_m
                             : scenario.world.source_depth_m;
  std::vector<PlumeSnapshot> out;
  for (const double t_s : mission_times_s) {
    // The world step at which run_single sampled mission time t_s.
    const auto target = spin + static_cast<std::uint64_t>(std::llround(std::max(0.0, t_s) / dt_s));
    while (plume.step_count() < target) plume.step();
    out.push_back(snapshot_of(plume, t_s, scenario.instruments.threshold_per_cm3, depth_m));
  }
  return out;
}

Mission replay_mission(const ResultsFolder& folder, std::uint32_t run_index) {
  const auto score = std::find_if(folder.scores.begin(), folder.scores.end(),
                                  [&](const Score& s) { return s.run == run_index; });
  if (score == folder.scores.end()) {
    throw std::runtime_error((folder.dir / results_files::kRuns).string() + ": no run " + std::to_string(run_index));
  }
  const Scenario& scenario = folder.scenario;
  Mission m;
  m.run_index = run_index;
  m.run_seed = score->seed;
  m.source_m = scenario.world.source_m;
  m.area = scenario.world.area;
  m.success_radius_m = scoring_params(scenario).success_radius_m;
  m.detection_threshold_per_cm3 = scenario.instruments.threshold_per_cm3;

  RunOptions options;
  options.record_trace = true;
  RunResult replay = run_single(scenario, run_index, m.run_seed, options);
  check_declarations(folder.scores, run_index, replay, m.warnings);
  m.end_t_s = replay.end_t_s;

  m.trajectory_from_trace = true;
  for (std::size_t k = 0; k < replay.vehicles.size(); ++k) {
    VehicleRunResult& v = replay.vehicles[k];
    MissionVehicle mv;
    mv.id = v.id;
    mv.home_m = k < scenario.vehicles.size() ? scenario.vehicles[k].home_m : Eigen::Vector2d::Zero();
    mv.lcdps = std::move(v.lcdps);
    // Only a declarator's first declaration is scored (scoring.h).
    for (const DeclarationRecord& d : v.declarations) {
      const bool seen = std::any_of(mv.declarations.begin(), mv.declarations.end(),
                                    [&](const DeclarationRecord& e) { return e.declarator == d.declarator; });
      if (!seen) mv.declarations.push_back(d);
    }
    const auto trace = std::find_if(folder.traces.begin(), folder.traces.end(), [&](const TraceFile& t) {
      return t.run_index == run_index && t.vehicle == v.id;
    });
    if (trace != folder.traces.end()) {
      mv.trace = read_trace_csv(trace->path);
      const bool same = mv.trace.size() == v.trace.size() &&
                        (mv.trace.empty() || (mv.trace.back().p_m - v.trace.back().p_m).norm() <= kPositionTolerance_m);
      if (!same) {
        m.warnings.push_back(trace->path.filename().string() +
                             ": the replayed trajectory differs from the recorded one; the recorded one is drawn");
      }
    } else {
      mv.trace = std::move(v.trace);
      m.trajectory_from_trace = false;
    }
    for (const DeclarationRecord& d : mv.declarations) {
      if (!m.first_declaration_t_s || d.t_s < *m.first_declaration_t_s) m.first_declaration_t_s = d.t_s;
    }
    m.vehicles.push_back(std::move(mv));
  }
  return m;
}

}  // namespace plume::scenarios::report
