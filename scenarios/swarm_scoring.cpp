#include "scenarios/swarm_scoring.h"

#include "scenarios/confidence.h"
#include "scenarios/named_groups.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace plume::scenarios {

namespace {

// |Σ_{i≠j} (x_i − x_j)/|x_i − x_j|| < multiplicity of x_j: x_j is the median.
bool is_median_at(const std::vector<Eigen::Vector2d>& points, std::size_t j) {
  Eigen::Vector2d pull = Eigen::Vector2d::Zero();
  int multiplicity = 0;
  for (const Eigen::Vector2d& x : points) {
    const Eigen::Vector2d d = x - points[j];
    const double d_m = d.norm();
    if (d_m == 0.0) {
      ++multiplicity;
    } else {
      pull += d / d_m;
    }
  }
  // The margin keeps rounding from picking an end of a non-unique median segment.
  return pull.norm() < multiplicity - 1e-12;
}


void keep_min(std::optional<double>& into, const std::optional<double>& v) {
  if (v) into = into ? std::min(*into, *v) : *v;
}

SwarmRunScore score_group(std::uint32_t run, const std::string& name, const std::vector<const Score*>& list) {
  SwarmRunScore r;
  r.run = run;
  r.seed = list.front()->seed;
  r.declarator = name;
  std::vector<Eigen::Vector2d> errors;
  double sum_m = 0.0;
  for (const Score* s : list) {
    keep_min(r.near_source_t_s, s->near_source_t_s);
    keep_min(r.closest_approach_m, s->closest_neighbour_m);
    if (!s->error_m) continue;  // over time or lost: nothing declared
    ++r.declarations;
    sum_m += *s->error_m;
    keep_min(r.best_error_m, s->error_m);
    // The earliest declaration (the first in list order of equal times).
    if (!r.first_from_home_s || *s->t_s < *r.first_from_home_s) r.first_error_m = s->error_m;
    keep_min(r.first_from_home_s, s->t_s);
    errors.emplace_back(*s->dx_m, *s->dy_m);
  }
  if (r.declarations == 0) return r;
  if (r.near_source_t_s && *r.near_source_t_s <= *r.first_from_home_s) {
    r.first_t_d_s = *r.first_from_home_s - *r.near_source_t_s;
  }
  r.mean_error_m = sum_m / r.declarations;
  r.consensus_d_m = geometric_median(errors);
  r.consensus_error_m = r.consensus_d_m->norm();
  return r;
}

}  // namespace

Eigen::Vector2d geometric_median(const std::vector<Eigen::Vector2d>& points) {
  assert(!points.empty());
  for (std::size_t j = 0; j < points.size(); ++j) {
    if (is_median_at(points, j)) return points[j];
  }
  Eigen::Vector2d y = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& x : points) y += x;
  y /= static_cast<double>(points.size());
  for (int it = 0; it < kWeiszfeldMaxIterations; ++it) {
    Eigen::Vector2d num = Eigen::Vector2d::Zero();
    double den = 0.0;
    for (const Eigen::Vector2d& x : points) {
      const double d_m = (x - y).norm();
      if (d_m == 0.0) continue;  // on a data point that is not the median (rounding): step off it
      num += x / d_m;
      den += 1.0 / d_m;
    }
    const Eigen::Vector2d next = num / den;
    const double step_m = (next - y).norm();
    y = next;
    if (step_m <= kWeiszfeldToleranceM) break;
  }
  return y;
}

std::vector<SwarmRunScore> score_swarm_runs(const std::vector<Score>& scores) {
  // run -> group -> scores, in first-seen order.
  std::vector<std::pair<std::uint32_t, std::vector<std::pair<std::string, std::vector<const Score*>>>>> runs;
  for (const Score& s : scores) {
    auto it = std::find_if(runs.begin(), runs.end(), [&](const auto& r) { return r.first == s.run; });
    if (it == runs.end()) {
      runs.emplace_back(s.run, std::vector<std::pair<std::string, std::vector<const Score*>>>{});
      it = runs.end() - 1;
      it->second.emplace_back(kAllDeclarators, std::vector<const Score*>{});
    }
    it->second.front().second.push_back(&s);
    it->second[group_index(it->second, s.declarator)].second.push_back(&s);
  }
  std::vector<SwarmRunScore> out;
  for (const auto& [run, groups] : runs) {
    for (const auto& [name, list] : groups) out.push_back(score_group(run, name, list));
  }
  return out;
}

std::vector<std::pair<std::string, SwarmSummary>> summarize_swarm(const std::vector<SwarmRunScore>& runs,
                                                                  double success_radius_m, double min_separation_m) {
  struct Sums {
    MeanAccumulator consensus_m, best_m, mean_m, first_s, first_t_d_s, first_error_m, closest_m;
  };
  std::vector<std::pair<std::string, SwarmSummary>> out;
  std::vector<std::pair<std::string, Sums>> sums;
  for (const SwarmRunScore& r : runs) {
    SwarmSummary& m = out[group_index(out, r.declarator)].second;
    Sums& s = sums[group_index(sums, r.declarator)].second;
    ++m.runs;
    m.min_separation_m = min_separation_m;
    if (r.closest_approach_m) {
      ++m.runs_with_closest_approach;
      s.closest_m.add(*r.closest_approach_m);
      keep_min(m.min_closest_approach_m, r.closest_approach_m);
      m.runs_below_min_separation += *r.closest_approach_m < min_separation_m ? 1U : 0U;
    }
    if (!r.declarations) continue;
    ++m.runs_declared;
    m.declarations += r.declarations;
    m.consensus_success += *r.consensus_error_m <= success_radius_m ? 1U : 0U;
    m.best_success += *r.best_error_m <= success_radius_m ? 1U : 0U;
    m.first_success += *r.first_error_m <= success_radius_m ? 1U : 0U;
    s.first_error_m.add(*r.first_error_m);
    s.consensus_m.add(*r.consensus_error_m);
    s.best_m.add(*r.best_error_m);
    s.mean_m.add(*r.mean_error_m);
    s.first_s.add(*r.first_from_home_s);
    if (r.first_t_d_s) s.first_t_d_s.add(*r.first_t_d_s);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    SwarmSummary& m = out[i].second;
    const Sums& s = sums[i].second;
    m.consensus_success_rate = m.runs ? static_cast<double>(m.consensus_success) / m.runs : 0.0;
    m.best_success_rate = m.runs ? static_cast<double>(m.best_success) / m.runs : 0.0;
    m.consensus_success_rate_ci95 = wilson_interval(m.consensus_success, m.runs);
    m.best_success_rate_ci95 = wilson_interval(m.best_success, m.runs);
    m.first_success_rate = m.runs ? static_cast<double>(m.first_success) / m.runs : 0.0;
    m.first_success_rate_ci95 = wilson_interval(m.first_success, m.runs);
    m.mean_first_error_m = s.first_error_m.mean();
    m.mean_first_error_m_ci95 = s.first_error_m.interval();
    m.mean_consensus_error_m = s.consensus_m.mean();
    m.mean_consensus_error_m_ci95 = s.consensus_m.interval();
    m.mean_best_error_m = s.best_m.mean();
    m.mean_best_error_m_ci95 = s.best_m.interval();
    m.mean_error_m = s.mean_m.mean();
    m.mean_error_m_ci95 = s.mean_m.interval();
    m.mean_first_from_home_s = s.first_s.mean();
    m.mean_first_from_home_s_ci95 = s.first_s.interval();
    m.mean_first_t_d_s = s.first_t_d_s.mean();
    m.mean_first_t_d_s_ci95 = s.first_t_d_s.interval();
    if (m.runs_with_closest_approach) {
      m.mean_closest_approach_m = s.closest_m.mean();
      m.mean_closest_approach_m_ci95 = s.closest_m.interval();
      m.below_min_separation_rate = static_cast<double>(m.runs_below_min_separation) / m.runs_with_closest_approach;
      m.below_min_separation_rate_ci95 = wilson_interval(m.runs_below_min_separation, m.runs_with_closest_approach);
    }
  }
  return out;
}

}  // namespace plume::scenarios
