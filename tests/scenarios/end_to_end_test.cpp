// Real runs on the pure world and vehicle cores, through the batch runner.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>

#include "scenarios/batch_runner.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"
#include "scenarios/single_run.h"
#include "test_paths.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

Scenario paper(std::uint32_t runs, std::uint64_t seed) {
  Scenario s = load_scenario_file(testing::source_dir() / "scenarios" / "paper_table1.json");
  s.runs = runs;
  s.master_seed = seed;
  return s;
}

BatchOptions quiet(const fs::path& dir, unsigned jobs) { return testing::quiet_batch(dir, jobs); }

TEST(EndToEnd, TwentyPaperRunsMostlySucceed) {
  const auto dir = testing::scratch_dir();
  const BatchResult r = run_batch(paper(20, 424242), quiet(dir, 2));
  ASSERT_EQ(r.summary.by_declarator.size(), 2u);
  for (const auto& [name, m] : r.summary.by_declarator) {
    EXPECT_EQ(m.runs, 20u) << name;
    EXPECT_GE(m.success, 18u) << name;  // the paper's 98 % allows at most 0.4 failures in 20
    ASSERT_TRUE(m.mean_error_m) << name;
    EXPECT_LT(*m.mean_error_m, 5.0) << name;
    ASSERT_TRUE(m.mean_time_to_declare_s) << name;
    EXPECT_GT(*m.mean_time_to_declare_s, 0.0) << name;
  }
}

TEST(EndToEnd, OneAndTwoJobsWriteIdenticalRuns) {
  const auto dir = testing::scratch_dir();
  const Scenario s = paper(4, 99);
  run_batch(s, quiet(dir / "j1", 1));
  run_batch(s, quiet(dir / "j2", 2));
  const std::string one = slurp(dir / "j1" / "runs.jsonl");
  EXPECT_FALSE(one.empty());
  EXPECT_EQ(one, slurp(dir / "j2" / "runs.jsonl"));
}

TEST(EndToEnd, SingleRunIsDeterministicAndTracesEveryStep) {
  const Scenario s = paper(1, 5);
  RunOptions o;
  o.record_trace = true;
  const RunResult a = run_single(s, 0, run_seed_for(s, 0), o);
  const RunResult b = run_single(s, 0, run_seed_for(s, 0), o);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.vehicles.size(), 1u);
  const auto& v = a.vehicles[0];
  ASSERT_FALSE(v.trace.empty());
  EXPECT_EQ(v.trace.front().p_m, s.vehicles[0].home_m);
  EXPECT_DOUBLE_EQ(v.trace.front().t_s, 0.0);
  EXPECT_NEAR(v.trace[1].t_s - v.trace[0].t_s, s.world.dt_s, 1e-12);
  EXPECT_LE(a.end_t_s, s.mission.t_max_s + s.mission.control_period_s + 1e-9);
  for (const auto& d : v.declarations) EXPECT_LE(d.t_s, a.end_t_s);
  // Different runs see different plumes.
  EXPECT_FALSE(run_single(s, 1, run_seed_for(s, 1), {}) == run_single(s, 0, run_seed_for(s, 0), {}));
}


// swarm3_coop.json sends every vehicle home at the first cooperative
// declaration: its own SIZ_T and SIZ_F, if they had not declared by then, did
// not fail by T_max — the search ended (README "Swarm", outcomes). The time
// the search was over is the first period after that declaration, on every
// vehicle; without the switch the search goes on to T_max.
TEST(EndToEnd, ACooperativeDeclarationThatEndsTheSearchScoresTheUndeclaredAsSearchEnded) {
  const Scenario on = load_scenario_file(testing::source_dir() / "scenarios" / "swarm3_coop.json");
  const Scenario off = load_scenario_file(testing::source_dir() / "scenarios" / "swarm3_coop_own.json");
  int ended = 0;
  for (std::uint32_t run = 0; run < 2; ++run) {
    const RunResult a = run_single(on, run, run_seed_for(on, run), {});
    double first_s = std::numeric_limits<double>::infinity();
    for (const VehicleRunResult& v : a.vehicles)
      for (const DeclarationRecord& d : v.declarations)
        if (d.declarator == "swarm_siz_f_mean_flow") first_s = std::min(first_s, d.t_s);
    ASSERT_TRUE(std::isfinite(first_s)) << "run " << run;
    for (const VehicleRunResult& v : a.vehicles) {
      ASSERT_TRUE(v.search_over_t_s) << v.id;
      EXPECT_GE(*v.search_over_t_s, first_s) << v.id;
      EXPECT_LE(*v.search_over_t_s, first_s + 2 * on.mission.control_period_s + 1e-9) << v.id;
    }
    for (const Score& s : score_run(scoring_params(on), a)) {
      const bool declared = s.outcome == Outcome::kSuccess || s.outcome == Outcome::kSpurious;
      EXPECT_EQ(s.outcome == Outcome::kSearchEnded, !declared) << "run " << run << " " << s.vehicle << " " << s.declarator;
      ended += s.outcome == Outcome::kSearchEnded;
    }
    for (const Score& s : score_run(scoring_params(off), run_single(off, run, run_seed_for(off, run), {})))
      EXPECT_NE(s.outcome, Outcome::kSearchEnded) << "run " << run << " " << s.vehicle << " " << s.declarator;
  }
  EXPECT_GT(ended, 0);
}

// The per-vehicle target is measured on swarm3_coop_own.json (README "Swarm"):
// that rests on its runs being swarm3_coop.json's up to the first cooperative
// declaration — every declaration and LCDP until then the same — after which
// the vehicles fly on and their own declarators still declare.
TEST(EndToEnd, WithoutTheEndOfSearchSwitchARunIsTheSameUpToTheFirstCooperativeDeclaration) {
  const Scenario on = load_scenario_file(testing::source_dir() / "scenarios" / "swarm3_coop.json");
  const Scenario off = load_scenario_file(testing::source_dir() / "scenarios" / "swarm3_coop_own.json");
  ASSERT_EQ(on.master_seed, off.master_seed);
  int own_declarations_after = 0;
  for (std::uint32_t run = 0; run < 4; ++run) {
    const RunResult a = run_single(on, run, run_seed_for(on, run), {});
    const RunResult b = run_single(off, run, run_seed_for(off, run), {});
    double first_s = std::numeric_limits<double>::infinity();
    for (const VehicleRunResult& v : a.vehicles)
      for (const DeclarationRecord& d : v.declarations)
        if (d.declarator == "swarm_siz_f_mean_flow") first_s = std::min(first_s, d.t_s);
    ASSERT_TRUE(std::isfinite(first_s)) << "run " << run << ": no cooperative declaration";
    ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
    for (std::size_t k = 0; k < a.vehicles.size(); ++k) {
      auto until = [](const auto& records, double t_s) {
        std::vector<std::decay_t<decltype(records.front())>> out;
        for (const auto& r : records)
          if (r.t_s <= t_s) out.push_back(r);
        return out;
      };
      // An LCDP is stamped with its last detection but recorded when Track-Out
      // ends (track_in_hold_s + track_out_duration_s later), so one stamped
      // just before the declaration may be recorded after it — or, with the
      // switch, never.
      const vehicles::MaintainPlumeParams& m = on.vehicles[k].agent.maintain_plume;
      const double recorded_by_s = first_s - m.track_in_hold_s - m.track_out_duration_s - 1.0;
      EXPECT_EQ(until(a.vehicles[k].declarations, first_s), until(b.vehicles[k].declarations, first_s))
          << "run " << run << " " << a.vehicles[k].id;
      EXPECT_EQ(until(a.vehicles[k].lcdps, recorded_by_s), until(b.vehicles[k].lcdps, recorded_by_s))
          << "run " << run << " " << a.vehicles[k].id;
      EXPECT_GE(b.vehicles[k].end_t_s, a.vehicles[k].end_t_s);
      for (const DeclarationRecord& d : b.vehicles[k].declarations)
        own_declarations_after += d.t_s > first_s && d.declarator != "swarm_siz_f_mean_flow";
    }
  }
  EXPECT_GT(own_declarations_after, 0);  // the vehicles' own SIZ_T / SIZ_F go on declaring
}

// The three field encounters the one-period avoidance law lost on runs
// 0–299 of swarm3_coop_own.json (master seed 3, results revision 3: runs 37,
// 75 and 118 at 4.04, 3.53 and 0.07 m — vehicles on cloverleaf legs closing
// nearly head-on, README "Swarm"), replayed: with the encounter memory all
// three keep the minimum separation. And the one the encounter memory still
// lost on 1000 runs (results revision 4: run 885 at 0.67 m, three vehicles
// squeezed at one cloverleaf after the cooperative declaration): with the
// turns of swarm3_coop_own only one of them flies it. And the one the turns
// still lost (run 572 at 4.63 m: two vehicles turning into a near head-on
// close, the pass side taken from c = 0.14 m held against both turns while c
// lay 2–3 m on the other side): the side now follows c once it lies
// kSideSwitchM on the other side (vehicles/avoidance.h).
TEST(EndToEnd, TheEncountersTheOnePeriodAvoidanceLostKeepTheMinimumSeparation) {
  const Scenario s = load_scenario_file(testing::source_dir() / "scenarios" / "swarm3_coop_own.json");
  for (const std::uint32_t run : {37u, 75u, 118u, 885u, 572u}) {
    const RunResult r = run_single(s, run, run_seed_for(s, run), {});
    double closest_m = std::numeric_limits<double>::infinity();
    for (const VehicleRunResult& v : r.vehicles) {
      ASSERT_TRUE(v.closest_neighbour_m) << "run " << run << " " << v.id;
      closest_m = std::min(closest_m, *v.closest_neighbour_m);
    }
    EXPECT_GE(closest_m, s.vehicles[0].agent.avoidance.min_separation_m) << "run " << run;
  }
}

}  // namespace
}  // namespace plume::scenarios
