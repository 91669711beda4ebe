// The swarm scorer: the geometric median on hand-computed sets, per-run swarm
// scores (first time, best, mean, consensus) and their summary, and the
// summary.json / table.md sections they fill; the swarm's clock, its closest
// approach and swarm.jsonl.
#include "scenarios/swarm_scoring.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/closest_approach.h"
#include "scenarios/results_summary.h"
#include "scenarios/results_swarm.h"
#include "scenarios/results_table.h"
#include "scenarios/scoring.h"

namespace plume::scenarios {
namespace {

using V = Eigen::Vector2d;

TEST(GeometricMedian, OfThreeCollinearPointsIsTheMiddleOne) {
  EXPECT_EQ(geometric_median({V(0, 0), V(1, 0), V(5, 0)}), V(1, 0));
  EXPECT_EQ(geometric_median({V(5, 5), V(-3, -3), V(1, 1)}), V(1, 1));
}

TEST(GeometricMedian, OfASquaresCornersIsItsCentre) {
  const V m = geometric_median({V(0, 0), V(4, 0), V(4, 4), V(0, 4)});
  EXPECT_NEAR(m.x(), 2.0, 1e-12);
  EXPECT_NEAR(m.y(), 2.0, 1e-12);
}

TEST(GeometricMedian, OnePointTwoPointsAndARepeatedPoint) {
  EXPECT_EQ(geometric_median({V(3, -2)}), V(3, -2));
  EXPECT_EQ(geometric_median({V(0, 0), V(6, 2)}), V(3, 1));  // not unique: the midpoint
  // A point declared twice outweighs one far away: the median sits on it.
  EXPECT_EQ(geometric_median({V(1, 1), V(1, 1), V(40, -7)}), V(1, 1));
}

TEST(GeometricMedian, AnObtuseVertexOf120DegreesOrMoreIsTheMedian) {
  // Angle at the origin between (10, 0) and (−1, 1) is 135°.
  EXPECT_EQ(geometric_median({V(10, 0), V(0, 0), V(-1, 1)}), V(0, 0));
}

TEST(GeometricMedian, OtherwiseTheFermatPointWhereTheUnitPullsCancel) {
  // Equilateral triangle: the centre.
  const double h = std::sqrt(3.0);
  const V c = geometric_median({V(0, 0), V(2, 0), V(1, h)});
  EXPECT_NEAR(c.x(), 1.0, 1e-9);
  EXPECT_NEAR(c.y(), h / 3.0, 1e-9);
  // A right triangle 4 × 3: the unit vectors to the corners sum to zero there.
  const std::vector<V> pts = {V(0, 0), V(4, 0), V(0, 3)};
  const V m = geometric_median(pts);
  V pull = V::Zero();
  for (const V& p : pts) pull += (p - m).normalized();
  EXPECT_LT(pull.norm(), 1e-8);
  // The median beats the centroid on the sum of distances.
  auto cost = [&](const V& y) { double s = 0; for (const V& p : pts) s += (p - y).norm(); return s; };
  EXPECT_LT(cost(m), cost(V(4.0 / 3.0, 1.0)));
}

Score declared(std::uint32_t run, std::string vehicle, std::string declarator, double t_s, V d_m) {
  Score s;
  s.run = run;
  s.vehicle = std::move(vehicle);
  s.declarator = std::move(declarator);
  s.t_s = t_s;
  s.dx_m = d_m.x();
  s.dy_m = d_m.y();
  s.x_m = 20.0 + d_m.x();
  s.y_m = d_m.y();
  s.error_m = d_m.norm();
  s.outcome = *s.error_m <= 10.0 ? Outcome::kSuccess : Outcome::kSpurious;
  return s;
}

Score none(std::uint32_t run, std::string vehicle, std::string declarator, Outcome o = Outcome::kOverTime) {
  Score s;
  s.run = run;
  s.vehicle = std::move(vehicle);
  s.declarator = std::move(declarator);
  s.outcome = o;
  return s;
}

// Run 0: siz_t errors (3, 4) [5 m] at 200 s, (0, 1) [1 m] at 250 s, (30, 40)
// [50 m, spurious] at 180 s; siz_f (1, 0) at 300 s, nothing, lost. Run 1:
// nothing declared at all.
std::vector<Score> two_runs() {
  return {declared(0, "a", "siz_t", 200.0, V(3, 4)),    declared(0, "a", "siz_f", 300.0, V(1, 0)),
          declared(0, "b", "siz_t", 250.0, V(0, 1)),    none(0, "b", "siz_f"),
          declared(0, "c", "siz_t", 180.0, V(30, 40)),  none(0, "c", "siz_f", Outcome::kLost),
          none(1, "a", "siz_t"), none(1, "a", "siz_f"), none(1, "b", "siz_t"),
          none(1, "b", "siz_f"), none(1, "c", "siz_t"), none(1, "c", "siz_f")};
}

TEST(SwarmScoring, PerRunFirstBestMeanAndConsensusPerDeclaratorAndOverAll) {
  const std::vector<SwarmRunScore> r = score_swarm_runs(two_runs());
  ASSERT_EQ(r.size(), 6u);  // 2 runs × {all, siz_t, siz_f}
  EXPECT_EQ(r[0].declarator, kAllDeclarators);
  EXPECT_EQ(r[1].declarator, "siz_t");
  EXPECT_EQ(r[2].declarator, "siz_f");

  const SwarmRunScore& all = r[0];
  EXPECT_EQ(all.declarations, 4u);
  EXPECT_DOUBLE_EQ(*all.first_from_home_s, 180.0);  // the spurious one counts: it was a declaration
  EXPECT_DOUBLE_EQ(*all.best_error_m, 1.0);
  EXPECT_DOUBLE_EQ(*all.mean_error_m, (5.0 + 1.0 + 1.0 + 50.0) / 4.0);
  // Median of (3,4), (1,0), (0,1), (30,40): at (3,4) the unit pulls toward the
  // others sum to (−0.554, −0.801), norm 0.974 < 1, so it is (3,4) itself —
  // the 50 m outlier pulls no harder than a near point.
  EXPECT_EQ(*all.consensus_d_m, V(3, 4));
  EXPECT_DOUBLE_EQ(*all.consensus_error_m, 5.0);

  const SwarmRunScore& t = r[1];
  EXPECT_EQ(t.declarations, 3u);
  // (0,1), (3,4), (30,40): the angle at (3,4) between the other two is 172°
  // (≥ 120°), so the median is (3,4) itself: error 5 m.
  EXPECT_EQ(*t.consensus_d_m, V(3, 4));
  EXPECT_DOUBLE_EQ(*t.consensus_error_m, 5.0);
  EXPECT_DOUBLE_EQ(*t.mean_error_m, 56.0 / 3.0);

  const SwarmRunScore& f = r[2];
  EXPECT_EQ(f.declarations, 1u);
  EXPECT_EQ(*f.consensus_d_m, V(1, 0));
  EXPECT_DOUBLE_EQ(*f.first_from_home_s, 300.0);

  for (std::size_t i = 3; i < 6; ++i) {
    EXPECT_EQ(r[i].run, 1u);
    EXPECT_EQ(r[i].declarations, 0u);
    EXPECT_FALSE(r[i].first_from_home_s || r[i].best_error_m || r[i].consensus_error_m);
  }
}

TEST(SwarmScoring, SummaryRatesAreOfAllRunsAndMeansOfRunsWithADeclaration) {
  const auto s = summarize_swarm(score_swarm_runs(two_runs()));
  ASSERT_EQ(s.size(), 3u);
  const SwarmSummary& t = s[1].second;
  EXPECT_EQ(s[1].first, "siz_t");
  EXPECT_EQ(t.runs, 2u);
  EXPECT_EQ(t.runs_declared, 1u);
  EXPECT_EQ(t.declarations, 3u);
  EXPECT_EQ(t.consensus_success, 1u);
  EXPECT_DOUBLE_EQ(t.consensus_success_rate, 0.5);
  EXPECT_EQ(t.best_success, 1u);
  EXPECT_DOUBLE_EQ(*t.mean_consensus_error_m, 5.0);
  EXPECT_DOUBLE_EQ(*t.mean_best_error_m, 1.0);
  EXPECT_DOUBLE_EQ(*t.mean_first_from_home_s, 180.0);
  // A 10 m consensus error is a success (closed bound), just past it is not.
  SwarmRunScore edge;
  edge.declarator = "x";
  edge.declarations = 1;
  edge.first_from_home_s = 1.0;
  edge.best_error_m = edge.mean_error_m = edge.consensus_error_m = 10.0;
  EXPECT_EQ(summarize_swarm({edge})[0].second.consensus_success, 1u);
  edge.consensus_error_m = std::nextafter(10.0, 11.0);
  EXPECT_EQ(summarize_swarm({edge})[0].second.consensus_success, 0u);
}

TEST(SwarmScoring, OnlyScenariosWithSeveralVehiclesGetASwarmSection) {
  EXPECT_TRUE(summarize_grouped({declared(0, "a", "siz_t", 1.0, V(1, 0))}).swarm.empty());
  const GroupedSummary g = summarize_grouped(two_runs());
  ASSERT_EQ(g.swarm.size(), 3u);
  EXPECT_EQ(g.swarm[0].first, kAllDeclarators);

  BatchInfo info;
  info.scenario = "swarm3";
  info.runs = 2;
  const auto j = summary_file_json(g, info);
  ASSERT_TRUE(j.contains("swarm"));
  EXPECT_EQ(j["swarm"].begin().key(), kAllDeclarators);
  const SwarmSummary back = swarm_summary_from_json(nlohmann::json::parse(j["swarm"]["siz_t"].dump()));
  EXPECT_EQ(back.consensus_success, g.swarm[1].second.consensus_success);
  EXPECT_EQ(back.mean_consensus_error_m, g.swarm[1].second.mean_consensus_error_m);
  EXPECT_FALSE(back.mean_first_from_home_s != g.swarm[1].second.mean_first_from_home_s);
  // A summary.json from before the one clock is still read (plume report of an old folder).
  auto old = nlohmann::json::parse(j["swarm"]["siz_t"].dump());
  old["mean_first_declaration_t_s"] = 180.0;
  for (const char* key : {"mean_first_from_home_s", "mean_first_t_d_s", "min_separation_m", "runs_with_closest_approach",
                          "min_closest_approach_m", "mean_closest_approach_m", "runs_below_min_separation",
                          "below_min_separation_rate"}) {
    old.erase(key);
  }
  const SwarmSummary from_old = swarm_summary_from_json(old);
  EXPECT_DOUBLE_EQ(*from_old.mean_first_from_home_s, 180.0);
  EXPECT_FALSE(from_old.min_closest_approach_m);
  EXPECT_FALSE(summary_file_json(summarize_grouped({declared(0, "a", "siz_t", 1.0, V(1, 0))}), info).contains("swarm"));

  TableInfo table;
  table.batch = info;
  const std::string md = table_markdown(g, table);
  EXPECT_NE(md.find("## Swarm"), std::string::npos);
  // Rates carry their Wilson intervals; a mean of one run has none.
  EXPECT_NE(md.find("| all declarators | 1 of 2 (50.00 %) | 4 | 1 of 2 (50.00 % [9.45, 90.55]) |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| SIZ_T | 1 of 2 (50.00 %) | 3 | 1 of 2 (50.00 % [9.45, 90.55]) | 5.00 m | "
                    "1 of 2 (50.00 % [9.45, 90.55]) | 1.00 m |"),
            std::string::npos)
      << md;
}

// table.md names the cooperative declarators for readers, as the report does
// (scenarios/declarator_display_name.h), with their parameters beside.
TEST(SwarmScoring, TheTableNamesCooperativeDeclaratorsForReaders) {
  const GroupedSummary g = summarize_grouped({declared(0, "a", "swarm_siz_f_confirmed", 200.0, V(1, 0)),
                                              declared(0, "b", "swarm_siz_f_confirmed", 200.1, V(1, 0))});
  TableInfo table;
  table.declarator_parameters["swarm_siz_f_confirmed"] = "ε_F = 7 m";
  const std::string md = table_markdown(g, table);
  EXPECT_NE(md.find("| ours: Cooperative SIZ_F (confirmed) (ε_F = 7 m) |"), std::string::npos) << md;
  EXPECT_EQ(md.find("SWARM_SIZ_F"), std::string::npos) << md;
}

// One clock: a vehicle that never declared but came near first starts the
// swarm's T_D; the time from leaving home is the earliest declaration itself.
TEST(SwarmScoring, FirstDeclarationOnBothClocksOfThePerVehicleRows) {
  std::vector<Score> s = {declared(0, "a", "siz_f", 300.0, V(1, 0)), declared(0, "b", "siz_f", 250.0, V(2, 0)),
                          none(0, "c", "siz_f")};
  s[0].near_source_t_s = 120.0;
  s[1].near_source_t_s = 200.0;
  s[2].near_source_t_s = 90.0;  // c was near first, then lost the plume
  const std::vector<SwarmRunScore> r = score_swarm_runs(s);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(*r[0].first_from_home_s, 250.0);
  EXPECT_DOUBLE_EQ(*r[0].near_source_t_s, 90.0);
  EXPECT_DOUBLE_EQ(*r[0].first_t_d_s, 160.0);
  EXPECT_DOUBLE_EQ(*r[0].first_error_m, 2.0);  // b's, the earliest, not a's better one
  const SwarmSummary first = summarize_swarm(r, 10.0)[0].second;
  EXPECT_EQ(first.first_success, 1u);
  EXPECT_DOUBLE_EQ(*first.mean_first_error_m, 2.0);
  EXPECT_EQ(summarize_swarm(r, 1.5)[0].second.first_success, 0u);  // 2 m is beyond a 1.5 m radius
  // Nobody near by the first declaration: no T_D, the time from home stays.
  for (Score& x : s) x.near_source_t_s = 400.0;
  const SwarmRunScore late = score_swarm_runs(s)[0];
  EXPECT_FALSE(late.first_t_d_s);
  EXPECT_DOUBLE_EQ(*late.first_from_home_s, 250.0);
  const SwarmSummary m = summarize_swarm(score_swarm_runs(s))[0].second;
  EXPECT_FALSE(m.mean_first_t_d_s);
  EXPECT_DOUBLE_EQ(*m.mean_first_from_home_s, 250.0);
}

TEST(SwarmScoring, ClosestApproachIsTheRunsLeastAndRunsBelowTheSeparationAreCounted) {
  std::vector<Score> s;
  const double closest[3][2] = {{7.0, 9.0}, {4.99, 6.0}, {5.0, 5.0}};  // per run, vehicles a and b
  for (std::uint32_t run = 0; run < 3; ++run) {
    for (int v = 0; v < 2; ++v) {
      Score x = none(run, v ? "b" : "a", "siz_f");
      x.closest_neighbour_m = closest[run][v];
      s.push_back(x);
    }
  }
  const std::vector<SwarmRunScore> r = score_swarm_runs(s);
  EXPECT_DOUBLE_EQ(*r[0].closest_approach_m, 7.0);
  EXPECT_DOUBLE_EQ(*r[2].closest_approach_m, 4.99);
  const SwarmSummary m = summarize_swarm(r, 10.0, 5.0)[0].second;
  EXPECT_EQ(m.runs_with_closest_approach, 3u);
  EXPECT_EQ(m.runs_below_min_separation, 1u);  // exactly 5 m is not below
  EXPECT_DOUBLE_EQ(m.below_min_separation_rate, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(*m.min_closest_approach_m, 4.99);
  EXPECT_DOUBLE_EQ(*m.mean_closest_approach_m, (7.0 + 4.99 + 5.0) / 3.0);
  EXPECT_EQ(summarize_swarm(r, 10.0, 6.0)[0].second.runs_below_min_separation, 2u);  // 7 m is not

  const auto line = nlohmann::json::parse(swarm_run_to_json_line(r[2], LineIdentity{"abc", 7}, 5.0));
  EXPECT_EQ(line.at("scenario_digest"), "abc");
  EXPECT_EQ(line.at("master_seed"), 7u);
  EXPECT_EQ(line.at("run"), 1u);
  EXPECT_EQ(line.at("declarator"), kAllDeclarators);
  EXPECT_DOUBLE_EQ(line.at("closest_approach_m").get<double>(), 4.99);
  EXPECT_TRUE(line.at("below_min_separation").get<bool>());
  EXPECT_TRUE(line.at("first_from_home_s").is_null());
}

TEST(ClosestApproach, TheLeastDistanceAtTheSameStepForBothVehiclesOfAPair) {
  ClosestApproach c(3);
  const V a[3] = {V(0, 0), V(1, 0), V(2, 0)};
  const V b[3] = {V(0, 10), V(1, 3), V(0, 0)};  // (0,0) meets a only at another step
  const V far[3] = {V(50, 0), V(50, 0), V(50, 0)};
  c.observe_pair(0, 1, a, b, 3);
  EXPECT_DOUBLE_EQ(*c.of(0), 2.0);  // step 2: (2,0) vs (0,0)
  EXPECT_DOUBLE_EQ(*c.of(1), 2.0);
  EXPECT_FALSE(c.of(2));
  c.observe_pair(0, 2, a, far, 3);
  EXPECT_DOUBLE_EQ(*c.of(0), 2.0);
  EXPECT_DOUBLE_EQ(*c.of(2), 48.0);
}

}  // namespace
}  // namespace plume::scenarios
