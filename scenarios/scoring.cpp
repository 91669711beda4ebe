#include "scenarios/scoring.h"

#include <limits>
#include "scenarios/named_groups.h"

#include <cmath>
#include <utility>

namespace plume::scenarios {

ErrorBin error_bin(double error_m) {
  if (error_m <= kBin2m) return ErrorBin::kWithin2m;
  if (error_m <= kBin5m) return ErrorBin::kWithin2To5m;
  if (error_m <= kBin10m) return ErrorBin::kWithin5To10m;
  return ErrorBin::kBeyond10m;
}

Score score_declarator(const ScoringParams& params, std::uint32_t run, std::uint64_t seed,
                       std::string vehicle, std::string declarator, const DeclaratorInput& input) {
  Score s;
  s.run = run;
  s.seed = seed;
  s.vehicle = std::move(vehicle);
  s.declarator = std::move(declarator);
  s.lcdps = input.lcdps_at_end;
  s.lcdp_stats = input.lcdp_stats;

  if (input.rejected_reason) {
    s.outcome = Outcome::kRejected;
    s.reason = input.rejected_reason;
    return s;
  }
  const auto& d = input.first_declaration;
  // A declaration after T_max does not count: the mission has failed by then.
  if (!d || d->t_s > params.t_max_s) {
    s.outcome = input.lost                       ? Outcome::kLost
                : input.search_over_before_t_max ? Outcome::kSearchEnded
                                                 : Outcome::kOverTime;
    return s;
  }
  s.x_m = d->p_m.x();
  s.y_m = d->p_m.y();
  s.t_s = d->t_s;
  s.lcdps = d->lcdps;

  const Eigen::Vector2d e = d->p_m - params.source_m;
  const double c = std::cos(params.mean_flow_direction_rad);
  const double sn = std::sin(params.mean_flow_direction_rad);
  // Rotate into the mean-flow frame: x along the flow, y to its left.
  s.dx_m = c * e.x() + sn * e.y();
  s.dy_m = -sn * e.x() + c * e.y();
  s.error_m = e.norm();
  s.outcome = *s.error_m <= params.success_radius_m ? Outcome::kSuccess : Outcome::kSpurious;

  // T_D, the paper's time cost (section IV: "defined by the period from the
  // time when the vehicle reaches a point within 10 meters to the source
  // location to the time when the odor source location is identified");
  // undefined if the vehicle had not been that close by then. The time from
  // leaving home (mission time 0) is kept beside it under its own name.
  s.t_from_home_s = d->t_s;
  if (input.first_near_source_t_s && *input.first_near_source_t_s <= d->t_s) {
    s.t_d_s = d->t_s - *input.first_near_source_t_s;
  }
  return s;
}

Summary summarize(const std::vector<const Score*>& scores) {
  Summary m;
  MeanAccumulator dx, dy, err, td, from_home;
  RatioAccumulator lcdp_interval;
  for (const Score* s : scores) {
    ++m.runs;
    m.lcdps.add(s->lcdp_stats);
    lcdp_interval.add(s->lcdp_stats.interval_sum_s, s->lcdp_stats.intervals());
    switch (s->outcome) {
      case Outcome::kSuccess: {
        ++m.success;
        dx.add(*s->dx_m);
        dy.add(*s->dy_m);
        err.add(*s->error_m);
        switch (error_bin(*s->error_m)) {
          case ErrorBin::kWithin2m: ++m.within_2m; break;
          case ErrorBin::kWithin2To5m: ++m.within_2_5m; break;
          case ErrorBin::kWithin5To10m: ++m.within_5_10m; break;
          case ErrorBin::kBeyond10m: break;  // only with a success radius above 10 m
        }
        if (s->t_d_s) td.add(*s->t_d_s);
        if (s->t_from_home_s) from_home.add(*s->t_from_home_s);
        break;
      }
      case Outcome::kSpurious: ++m.spurious; break;
      case Outcome::kOverTime: ++m.over_time; break;
      case Outcome::kLost: ++m.lost; break;
      case Outcome::kRejected: ++m.rejected; break;
      case Outcome::kSearchEnded: ++m.search_ended; break;
    }
  }
  m.success_rate = m.runs ? static_cast<double>(m.success) / m.runs : 0.0;
  m.mean_dx_m = dx.mean();
  m.mean_dy_m = dy.mean();
  m.mean_error_m = err.mean();
  m.mean_time_to_declare_s = td.mean();
  m.mean_t_from_home_s = from_home.mean();
  m.success_rate_ci95 = wilson_interval(m.success, m.runs);
  m.within_2m_share_ci95 = wilson_interval(m.within_2m, m.success);
  m.within_2_5m_share_ci95 = wilson_interval(m.within_2_5m, m.success);
  m.within_5_10m_share_ci95 = wilson_interval(m.within_5_10m, m.success);
  m.mean_dx_m_ci95 = dx.interval();
  m.mean_dy_m_ci95 = dy.interval();
  m.mean_error_m_ci95 = err.interval();
  m.mean_time_to_declare_s_ci95 = td.interval();
  m.mean_t_from_home_s_ci95 = from_home.interval();
  m.lcdp_mean_interval_s_ci95 = lcdp_interval.interval();
  return m;
}

GroupedSummary summarize_grouped(const std::vector<Score>& scores, double min_separation_m) {
  std::vector<std::pair<std::string, std::vector<const Score*>>> by_decl;
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::vector<const Score*>>>>>
      by_vehicle;
  for (const Score& s : scores) {
    by_decl[group_index(by_decl, s.declarator)].second.push_back(&s);
    auto& per_vehicle = by_vehicle[group_index(by_vehicle, s.vehicle)].second;
    per_vehicle[group_index(per_vehicle, s.declarator)].second.push_back(&s);
  }
  GroupedSummary g;
  for (const auto& [name, list] : by_decl) g.by_declarator.emplace_back(name, summarize(list));
  for (const auto& [vehicle, decls] : by_vehicle) {
    std::vector<std::pair<std::string, Summary>> rows;
    for (const auto& [name, list] : decls) rows.emplace_back(name, summarize(list));
    g.by_vehicle.emplace_back(vehicle, std::move(rows));
  }
  if (g.by_vehicle.size() > 1) {
    g.swarm_runs = score_swarm_runs(scores);
    g.swarm = summarize_swarm(g.swarm_runs, kBin10m, min_separation_m);
  }
  return g;
}

}  // namespace plume::scenarios

namespace plume::scenarios {

std::vector<Score> score_run(const ScoringParams& params, const RunResult& run) {
  std::vector<Score> out;
  for (const VehicleRunResult& v : run.vehicles) {
    for (const std::string& name : v.declarators) {
      DeclaratorInput in;
      in.first_near_source_t_s = v.first_near_source_t_s;
      in.lcdps_at_end = static_cast<std::uint32_t>(v.lcdps.size());
      in.lost = v.lost;
      in.search_over_before_t_max = v.search_over_t_s && *v.search_over_t_s < params.t_max_s;
      in.rejected_reason = v.rejected_reason;
      for (const DeclarationRecord& d : v.declarations) {
        if (d.declarator != name) continue;
        std::uint32_t recorded = 0;
        for (const LcdpRecord& l : v.lcdps) recorded += l.t_s <= d.t_s ? 1U : 0U;
        in.first_declaration = DeclarationInput{d.t_s, d.p_m, recorded};
        break;
      }
      in.lcdp_stats = lcdp_statistics(
          v.lcdps, in.first_declaration ? in.first_declaration->t_s : std::numeric_limits<double>::infinity());
      Score s = score_declarator(params, run.run_index, run.run_seed, v.id, name, in);
      s.near_source_t_s = v.first_near_source_t_s;
      s.closest_neighbour_m = v.closest_neighbour_m;
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace plume::scenarios
