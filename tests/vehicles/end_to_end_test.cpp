// The whole agent against the synthetic wedge plume (a stand-in for the world
// model): it finds the plume from the paper's home, traces it, declares with
// both SIZ_T and SIZ_F near the source, returns home and completes.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/vehicles/agent_driver.h"
#include "tests/vehicles/synthetic_plume.h"

namespace plume::vehicles {
namespace {

struct Outcome {
  std::vector<Declaration> declarations;
  bool complete = false;
  Mode mode = Mode::kFindPlume;
  double t_end_s = 0.0;
  std::size_t lcdps = 0;
};

Outcome fly(testing::SyntheticPlume plume) {
  MissionContext m;
  m.home_m = Eigen::Vector2d(80, -30);  // paper, section IV
  VehicleAgent a(AgentParams{}, m);
  std::size_t lcdp_events = 0;
  while (!a.mission_complete()) {
    testing::run_period(a, [&plume](const Pose& p) { return plume.sample(p); });
    lcdp_events += a.new_lcdps().size();
    a.clear_events();
  }
  EXPECT_EQ(lcdp_events, a.lcdp_queue().size());
  return Outcome{a.declarations(), a.mission_complete(), a.mode(), a.time_s(), a.lcdp_queue().size()};
}

// SIZ_T declares the mean of LCDPs that lie down-flow of the source, so it
// sits farther off than SIZ_F (the paper's Table I: mostly 2-5 m vs <= 2 m).
void expect_declared_near_source(const Outcome& o, const Eigen::Vector2d& source, double siz_t_tol_m,
                                 double siz_f_tol_m) {
  EXPECT_EQ(o.mode, Mode::kDone);
  EXPECT_LT(o.t_end_s, 1000.0);
  ASSERT_EQ(o.declarations.size(), 2u);
  bool t = false, f = false;
  for (const Declaration& d : o.declarations) {
    EXPECT_LT((d.p_m - source).norm(), d.declarator == "siz_t" ? siz_t_tol_m : siz_f_tol_m)
        << d.declarator;
    t = t || d.declarator == "siz_t";
    f = f || d.declarator == "siz_f";
  }
  EXPECT_TRUE(t && f);
}

TEST(EndToEnd, TracesASteadyWedgePlumeAndDeclaresNearTheSource) {
  const Outcome o = fly(testing::SyntheticPlume{});
  expect_declared_near_source(o, Eigen::Vector2d(20, 0), 1.0, 1.0);
  EXPECT_GE(o.lcdps, 7u);  // SIZ_F needs more than N_min = 6
}

TEST(EndToEnd, TracesAnIntermittentPlumeAndDeclaresNearTheSource) {
  // The cloverleaf of Fig. 2b re-contacts a continuous plume where leaves 1
  // and 2 cross it at the LCDP, so now and then the LCDPs stay a few metres
  // behind the source (the paper's SIZ_F: 88.8 % within 2 m, not all). Every
  // mission must declare within the 10 m success radius, and most within 2 m.
  const Eigen::Vector2d source(20, 0);
  int siz_f_within_2m = 0;
  constexpr int kSeeds = 12;
  for (unsigned seed = 1; seed <= kSeeds; ++seed) {
    testing::SyntheticPlume plume;
    plume.detect_probability = 0.1;
    plume.rng.seed(seed);
    const Outcome o = fly(plume);
    expect_declared_near_source(o, source, 10.0, 10.0);
    for (const Declaration& d : o.declarations) {
      if (d.declarator == "siz_f" && (d.p_m - source).norm() <= 2.0) ++siz_f_within_2m;
    }
  }
  EXPECT_GE(siz_f_within_2m, 2 * kSeeds / 3);
}

TEST(EndToEnd, TracesAPlumeInAnObliqueFlow) {
  testing::SyntheticPlume plume;
  plume.source_m = Eigen::Vector2d(25, 10);
  plume.flow_mps = Eigen::Vector2d(1.8, -0.9);
  const Outcome o = fly(plume);
  expect_declared_near_source(o, plume.source_m, 3.0, 2.0);
}

}  // namespace
}  // namespace plume::vehicles
