#include "scenarios/scoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace plume::scenarios {
namespace {

ScoringParams paper() {
  ScoringParams p;
  p.source_m = {20.0, 0.0};
  p.mean_flow_direction_rad = 0.0;
  p.t_max_s = 1000.0;
  return p;
}

DeclaratorInput declared_at(Eigen::Vector2d p_m, double t_s = 300.0, std::optional<double> near_s = 100.0) {
  DeclaratorInput in;
  in.first_declaration = DeclarationInput{t_s, p_m, 12};
  in.first_near_source_t_s = near_s;
  in.lcdps_at_end = 20;
  return in;
}

Score score(const DeclaratorInput& in, const ScoringParams& p = paper()) {
  return score_declarator(p, 3, 99, "auv1", "siz_f", in);
}

TEST(ErrorBin, UpperBoundsAreClosed) {
  EXPECT_EQ(error_bin(0.0), ErrorBin::kWithin2m);
  EXPECT_EQ(error_bin(2.0), ErrorBin::kWithin2m);
  EXPECT_EQ(error_bin(std::nextafter(2.0, 3.0)), ErrorBin::kWithin2To5m);
  EXPECT_EQ(error_bin(5.0), ErrorBin::kWithin2To5m);
  EXPECT_EQ(error_bin(std::nextafter(5.0, 6.0)), ErrorBin::kWithin5To10m);
  EXPECT_EQ(error_bin(10.0), ErrorBin::kWithin5To10m);
  EXPECT_EQ(error_bin(std::nextafter(10.0, 11.0)), ErrorBin::kBeyond10m);
}

TEST(Scoring, DeclarationExactlyTenMetresAwayIsASuccess) {
  const Score s = score(declared_at({30.0, 0.0}));
  EXPECT_EQ(s.outcome, Outcome::kSuccess);
  EXPECT_DOUBLE_EQ(*s.error_m, 10.0);
}

TEST(Scoring, DeclarationJustBeyondTenMetresIsSpurious) {
  const Score s = score(declared_at({20.0, -10.000001}));
  EXPECT_EQ(s.outcome, Outcome::kSpurious);
  EXPECT_NEAR(*s.error_m, 10.000001, 1e-9);
  EXPECT_TRUE(s.x_m.has_value());
}

TEST(Scoring, NoDeclarationIsOverTimeWithNullFields) {
  DeclaratorInput in;
  in.lcdps_at_end = 7;
  const Score s = score(in);
  EXPECT_EQ(s.outcome, Outcome::kOverTime);
  EXPECT_FALSE(s.x_m || s.y_m || s.t_s || s.error_m || s.dx_m || s.dy_m || s.t_from_home_s || s.t_d_s);
  EXPECT_EQ(s.lcdps, 7u);
}

TEST(Scoring, DeclarationAfterTmaxIsOverTime) {
  EXPECT_EQ(score(declared_at({20.0, 0.0}, 1000.0)).outcome, Outcome::kSuccess);
  EXPECT_EQ(score(declared_at({20.0, 0.0}, 1000.01)).outcome, Outcome::kOverTime);
}

TEST(Scoring, LostVehicleWithoutDeclarationIsLost) {
  DeclaratorInput in;
  in.lost = true;
  EXPECT_EQ(score(in).outcome, Outcome::kLost);
  DeclaratorInput declared = declared_at({21.0, 0.0});
  declared.lost = true;  // it declared before it was dropped: the declaration counts
  EXPECT_EQ(score(declared).outcome, Outcome::kSuccess);
}

// A cooperative declaration sent the vehicle home before this declarator
// declared: its search ended, it did not run out of time.
TEST(Scoring, NoDeclarationAfterTheSearchEndedBeforeTmaxIsSearchEnded) {
  DeclaratorInput ended;
  ended.search_over_before_t_max = true;
  EXPECT_EQ(score(ended).outcome, Outcome::kSearchEnded);
  ended.lost = true;  // dropped by the world: lost, whatever else
  EXPECT_EQ(score(ended).outcome, Outcome::kLost);
  DeclaratorInput declared = declared_at({21.0, 0.0});
  declared.search_over_before_t_max = true;  // it declared before the search ended: the declaration counts
  EXPECT_EQ(score(declared).outcome, Outcome::kSuccess);
}

TEST(ScoreRun, ASearchOverBeforeTmaxEndsTheUndeclaredOnlyAndTmaxItselfIsOverTime) {
  RunResult r;
  VehicleRunResult a;
  a.id = "a";
  a.declarators = {"siz_t", "swarm_siz_f"};
  a.declarations = {{"swarm_siz_f", 150.0, {21.0, 0.0}, 5}};
  a.search_over_t_s = 150.1;
  VehicleRunResult b = a;
  b.id = "b";
  b.declarations.clear();
  b.search_over_t_s = 1000.0;  // T_max passed: Return-Home at T_max is no early end
  r.vehicles = {a, b};
  const auto scores = score_run(paper(), r);
  ASSERT_EQ(scores.size(), 4u);
  EXPECT_EQ(scores[0].outcome, Outcome::kSearchEnded);
  EXPECT_EQ(scores[1].outcome, Outcome::kSuccess);
  EXPECT_EQ(scores[2].outcome, Outcome::kOverTime);
  EXPECT_EQ(scores[3].outcome, Outcome::kOverTime);
  const GroupedSummary g = summarize_grouped(scores);
  EXPECT_EQ(g.by_declarator[0].second.search_ended, 1u);
  EXPECT_EQ(g.by_declarator[0].second.over_time, 1u);
}

TEST(Scoring, ErrorsAreInTheMeanFlowFrame) {
  // Flow towards +y: declared 3 m down-flow (y = +3) and 1 m to the right of
  // the flow (x = +1, i.e. -1 on the flow frame's left-pointing y axis).
  ScoringParams p = paper();
  p.mean_flow_direction_rad = M_PI / 2;
  const Score s = score(declared_at({21.0, 3.0}), p);
  EXPECT_NEAR(*s.dx_m, 3.0, 1e-12);
  EXPECT_NEAR(*s.dy_m, -1.0, 1e-12);
  EXPECT_NEAR(*s.error_m, std::sqrt(10.0), 1e-12);
}

TEST(Scoring, TimeCostCountsFromLeavingHome) {
  // Mission time 0 is when the vehicle leaves home.
  EXPECT_DOUBLE_EQ(*score(declared_at({20.0, 1.0}, 300.0, 112.5)).t_from_home_s, 300.0);
  EXPECT_DOUBLE_EQ(*score(declared_at({20.0, 1.0}, 300.0, std::nullopt)).t_from_home_s, 300.0);
}

TEST(Scoring, TimeAfterNearCountsFromFirstComingWithinTenMetres) {
  EXPECT_DOUBLE_EQ(*score(declared_at({20.0, 1.0}, 300.0, 112.5)).t_d_s, 187.5);
  EXPECT_FALSE(score(declared_at({20.0, 1.0}, 300.0, std::nullopt)).t_d_s);
  // Came near only after declaring: undefined.
  EXPECT_FALSE(score(declared_at({20.0, 1.0}, 300.0, 301.0)).t_d_s);
}

TEST(ProximityTracker, RecordsFirstTimeWithinRadiusInclusive) {
  ProximityTracker t({20.0, 0.0}, 10.0);
  t.observe(1.0, {40.0, 0.0});
  EXPECT_FALSE(t.first_t_s());
  t.observe(2.0, {30.0, 0.0});  // exactly 10 m
  t.observe(3.0, {20.0, 0.0});
  ASSERT_TRUE(t.first_t_s());
  EXPECT_DOUBLE_EQ(*t.first_t_s(), 2.0);
}

TEST(Summary, CountsEveryOutcomeAndBinAndAveragesSuccessesOnly) {
  const ScoringParams p = paper();
  std::vector<Score> scores;
  auto add = [&](const DeclaratorInput& in) { scores.push_back(score(in, p)); };
  add(declared_at({22.0, 0.0}, 300.0, 100.0));   // 2 m: within 2, T_D 200
  add(declared_at({25.0, 0.0}, 400.0, 100.0));   // 5 m: 2-5, T_D 300
  add(declared_at({20.0, -10.0}, 500.0, 200.0)); // 10 m: 5-10, T_D 300
  add(declared_at({20.0, 0.5}, 250.0, std::nullopt));  // success, T_D undefined
  add(declared_at({40.0, 0.0}));                 // spurious
  add(DeclaratorInput{});                        // over time
  DeclaratorInput lost;
  lost.lost = true;
  add(lost);
  DeclaratorInput ended;
  ended.search_over_before_t_max = true;
  add(ended);

  std::vector<const Score*> ptrs;
  for (const auto& s : scores) ptrs.push_back(&s);
  const Summary m = summarize(ptrs);
  EXPECT_EQ(m.runs, 8u);
  EXPECT_EQ(m.success, 4u);
  EXPECT_DOUBLE_EQ(m.success_rate, 4.0 / 8.0);
  EXPECT_EQ(m.spurious, 1u);
  EXPECT_EQ(m.over_time, 1u);
  EXPECT_EQ(m.lost, 1u);
  EXPECT_EQ(m.search_ended, 1u);
  EXPECT_EQ(m.within_2m, 2u);
  EXPECT_EQ(m.within_2_5m, 1u);
  EXPECT_EQ(m.within_5_10m, 1u);
  EXPECT_DOUBLE_EQ(*m.mean_dx_m, (2.0 + 5.0 + 0.0 + 0.0) / 4);
  EXPECT_DOUBLE_EQ(*m.mean_dy_m, (0.0 + 0.0 - 10.0 + 0.5) / 4);
  EXPECT_DOUBLE_EQ(*m.mean_error_m, (2.0 + 5.0 + 10.0 + 0.5) / 4);
  EXPECT_DOUBLE_EQ(*m.mean_t_from_home_s, (300.0 + 400.0 + 500.0 + 250.0) / 4);
  EXPECT_DOUBLE_EQ(*m.mean_time_to_declare_s, (200.0 + 300.0 + 300.0) / 3);
}

TEST(Summary, NoSuccessesGiveNullMeans) {
  Score s;
  s.outcome = Outcome::kOverTime;
  const Summary m = summarize({&s});
  EXPECT_EQ(m.runs, 1u);
  EXPECT_FALSE(m.mean_dx_m || m.mean_error_m || m.mean_t_from_home_s || m.mean_time_to_declare_s);
  EXPECT_DOUBLE_EQ(m.success_rate, 0.0);
}

TEST(ScoreRun, OneScorePerVehicleAndDeclaratorFirstDeclarationCounts) {
  RunResult r;
  r.run_index = 5;
  r.run_seed = 42;
  VehicleRunResult a;
  a.id = "a";
  a.declarators = {"siz_t", "siz_f"};
  a.lcdps = {{10.0, {30, 0}, 0.0, 0}, {20.0, {25, 0}, 0.0, 3}, {30.0, {21, 0}, 0.0, 1}};
  a.declarations = {{"siz_f", 25.0, {21.0, 0.0}, 2}, {"siz_f", 40.0, {60.0, 0.0}, 3}};
  a.first_near_source_t_s = 15.0;
  VehicleRunResult b;
  b.id = "b";
  b.declarators = {"siz_t"};
  r.vehicles = {a, b};

  const auto scores = score_run(paper(), r);
  ASSERT_EQ(scores.size(), 3u);
  EXPECT_EQ(scores[0].vehicle, "a");
  EXPECT_EQ(scores[0].declarator, "siz_t");
  EXPECT_EQ(scores[0].outcome, Outcome::kOverTime);
  EXPECT_EQ(scores[0].lcdps, 3u);
  EXPECT_EQ(scores[1].declarator, "siz_f");
  EXPECT_EQ(scores[1].outcome, Outcome::kSuccess);
  EXPECT_DOUBLE_EQ(*scores[1].x_m, 21.0);
  EXPECT_DOUBLE_EQ(*scores[1].t_from_home_s, 25.0);
  EXPECT_DOUBLE_EQ(*scores[1].t_d_s, 10.0);
  EXPECT_EQ(scores[1].lcdps, 2u);  // LCDPs recorded by t = 25 s
  // The LCDP statistics stop at the declaration too: two LCDPs, one interval.
  EXPECT_EQ(scores[1].lcdp_stats.contact_origin, (std::array<std::uint32_t, 4>{1, 0, 0, 1}));
  EXPECT_EQ(scores[1].lcdp_stats.intervals(), 1u);
  EXPECT_DOUBLE_EQ(scores[1].lcdp_stats.interval_sum_s, 10.0);
  // siz_t never declared: every LCDP of the mission.
  EXPECT_EQ(scores[0].lcdp_stats.contact_origin, (std::array<std::uint32_t, 4>{1, 1, 0, 1}));
  EXPECT_EQ(scores[0].lcdp_stats.intervals(), 2u);
  EXPECT_EQ(scores[1].run, 5u);
  EXPECT_EQ(scores[1].seed, 42u);
  EXPECT_EQ(scores[2].vehicle, "b");
  EXPECT_EQ(scores[2].outcome, Outcome::kOverTime);

  const GroupedSummary g = summarize_grouped(scores);
  ASSERT_EQ(g.by_declarator.size(), 2u);
  EXPECT_EQ(g.by_declarator[0].first, "siz_t");
  EXPECT_EQ(g.by_declarator[0].second.runs, 2u);
  ASSERT_EQ(g.by_vehicle.size(), 2u);
  EXPECT_EQ(g.by_vehicle[1].first, "b");
  EXPECT_EQ(g.by_vehicle[1].second.size(), 1u);
}

TEST(Outcome, NamesRoundTrip) {
  for (Outcome o : {Outcome::kSuccess, Outcome::kSpurious, Outcome::kOverTime, Outcome::kLost, Outcome::kRejected,
                    Outcome::kSearchEnded}) {
    EXPECT_EQ(outcome_from_string(to_string(o)), o);
  }
  EXPECT_FALSE(outcome_from_string("won"));
}

}  // namespace
}  // namespace plume::scenarios
