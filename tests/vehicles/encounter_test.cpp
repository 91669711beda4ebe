// Avoidance with encounter memory. The law on its own in the two geometries
// where the one-period law (−c/|c| re-decided every period) lost the side:
// a pair closing nearly head-on whose constant-velocity closest approach c
// swaps sides from one period to the next (run 80, README "Swarm"), and a
// neighbour in a turn that sweeps the predicted pass across; the one-period
// law's escape flips by about 180° in both, this law keeps its side. Then
// scripted pairs (no seed) flown closed-loop — nearly head-on, both in a
// full-rudder turn, one turning across a straight track — each within 2 m
// without avoidance and kept beyond the minimum separation with it; and the
// memory on its own. The field encounters the one-period law lost in closed
// loop (runs 75 and 118 of swarm3_coop_own) are replayed in
// tests/scenarios/end_to_end_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "tests/vehicles/agent_driver.h"
#include "tests/vehicles/swarm_driver.h"
#include "vehicles/angles.h"
#include "vehicles/avoidance.h"
#include "vehicles/encounter_memory.h"

namespace plume::vehicles {
namespace {

using testing::fly_swarm;
using testing::Swarm;

// Find-Plume replaced by a scripted track at 2 m/s: a fixed heading, or round
// a centre at radius_m (sense +1 counter-clockwise), the tangent heading
// turned in or out by up to 30° to hold the radius — at 8 m a turn near the
// model's full-rudder rate (≈ 6 m radius).
class ScriptedTrack final : public FindPlumeBehavior {
 public:
  static std::unique_ptr<FindPlumeBehavior> straight(double heading_rad) {
    auto t = std::make_unique<ScriptedTrack>();
    t->heading_rad_ = heading_rad;
    return t;
  }
  static std::unique_ptr<FindPlumeBehavior> circle(Eigen::Vector2d centre_m, double radius_m, int sense) {
    auto t = std::make_unique<ScriptedTrack>();
    t->centre_m_ = centre_m;
    t->radius_m_ = radius_m;
    t->sense_ = sense;
    return t;
  }
  void start(const Eigen::Vector2d&, double, const Eigen::AlignedBox2d&) override {}
  Command step(const Eigen::Vector2d& p_m, double, const Eigen::AlignedBox2d&) override {

    if (sense_ == 0) return Command{heading_rad_, 2.0};
    const Eigen::Vector2d r = p_m - centre_m_;
    const double tangent_rad = std::atan2(r.y(), r.x()) + sense_ * 0.5 * kPi;
    const double in_rad = 0.5 * kPi * std::clamp((r.norm() - radius_m_) / 2.0, -1.0, 1.0);
    return Command{tangent_rad + sense_ * in_rad, 2.0};
  }

 private:
  double heading_rad_ = 0.0;
  Eigen::Vector2d centre_m_ = Eigen::Vector2d::Zero();
  double radius_m_ = 0.0;
  int sense_ = 0;
};

// One vehicle of a scripted pair: home, the heading it starts on, its track.
struct Leg {
  Eigen::Vector2d home_m;
  double start_heading_rad;
  std::unique_ptr<FindPlumeBehavior> (*make)(const Leg&);
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  int sense = 0;
};

std::unique_ptr<FindPlumeBehavior> straight_on(const Leg& l) { return ScriptedTrack::straight(l.start_heading_rad); }
std::unique_ptr<FindPlumeBehavior> round_centre(const Leg& l) { return ScriptedTrack::circle(l.centre_m, 8.0, l.sense); }
void add(Swarm& swarm, const Leg& leg, bool avoid) {
  AgentParams p;
  p.avoidance.enabled = avoid;
  MissionContext m;
  // The agent starts heading for the area's centre: put it on the leg's start heading.
  const Eigen::Vector2d ahead = leg.home_m + 100.0 * Eigen::Vector2d(std::cos(leg.start_heading_rad), std::sin(leg.start_heading_rad));
  m.area_m = Eigen::AlignedBox2d(ahead - Eigen::Vector2d(500, 500), ahead + Eigen::Vector2d(500, 500));
  m.home_m = leg.home_m;
  AgentParts parts;
  parts.find_plume = leg.make(leg);
  swarm.emplace_back(p, m, std::move(parts));
}

double closest_m(const std::vector<Leg>& legs, bool avoid, int periods) {
  Swarm s;
  for (const Leg& l : legs) add(s, l, avoid);
  return fly_swarm(s, [](std::size_t, const Pose& p) { return testing::quiet_sample(p, {2.0, 0.0}); }, periods)
      .min_separation_m;
}

struct Encounter {
  std::string name;
  std::vector<Leg> legs;
};

// Heading of a circle's tangent at angle phi (sense +1: counter-clockwise).
double tangent_rad(double phi_rad, int sense) { return phi_rad + sense * 0.5 * kPi; }

Leg on_circle(Eigen::Vector2d centre_m, double phi_rad, int sense) {
  return Leg{centre_m + 8.0 * Eigen::Vector2d(std::cos(phi_rad), std::sin(phi_rad)), tangent_rad(phi_rad, sense),
             round_centre, centre_m, sense};
}

std::vector<Encounter> encounters() {
  std::vector<Encounter> e;
  // Nearly head-on on straight tracks, 60 m apart, offsets from 0 to 20 cm:
  // c is a few centimetres for most of the approach.
  for (double offset_m : {0.0, 0.02, 0.05, 0.2}) {
    e.push_back({"head-on, offset " + std::to_string(offset_m) + " m",
                 {Leg{{0.0, 0.0}, 0.0, straight_on}, Leg{{60.0, offset_m}, kPi, straight_on}}});
  }
  // Nearly head-on with a slight angle (20° off reciprocal), as in the
  // cloverleaf legs of run 80 (headings 44° and −117°).
  for (double offset_m : {0.0, 0.1}) {
    const double h = deg_to_rad(160.0);
    const Eigen::Vector2d b = Eigen::Vector2d(30.0, 0.0) - 30.0 * Eigen::Vector2d(std::cos(h), std::sin(h));
    e.push_back({"160 deg, offset " + std::to_string(offset_m) + " m",
                 {Leg{{0.0, 0.0}, 0.0, straight_on}, Leg{b + Eigen::Vector2d(0.0, offset_m), h, straight_on}}});
  }
  // Both in a full-rudder turn (counter-clockwise circles of 8 m, tangent at
  // the origin), meeting head-on at the tangent point: B half a circle
  // behind A's mirror image, its circle shifted by a few centimetres.
  for (double shift_m : {0.0, 0.05, 0.3}) {
    e.push_back({"both turning, shift " + std::to_string(shift_m) + " m",
                 {on_circle({-8.0, 0.0}, -0.5 * kPi, 1), on_circle({8.0, shift_m}, 0.5 * kPi, 1)}});
  }
  // One turning, one on a straight track into its circle, timed to meet it
  // (B starts x0 m east, heading west).
  for (const Eigen::Vector2d& b : {Eigen::Vector2d(20.0, 0.0), Eigen::Vector2d(26.0, -5.5), Eigen::Vector2d(49.0, -5.5)}) {
    e.push_back({"turning meets straight, from (" + std::to_string(b.x()) + ", " + std::to_string(b.y()) + ")",
                 {on_circle({0.0, 0.0}, 0.0, 1), Leg{b, kPi, straight_on}}});
  }
  return e;
}

TEST(Encounters, ScriptedNearHeadOnAndMidTurnPairsKeepTheMinimumSeparation) {
  const double min_m = AvoidanceParams{}.min_separation_m;
  for (const Encounter& e : encounters()) {
    const double blind_m = closest_m(e.legs, false, 400);
    EXPECT_LT(blind_m, 2.0) << e.name << ": not a threat without avoidance";
    const double kept_m = closest_m(e.legs, true, 400);
    EXPECT_GE(kept_m, min_m) << e.name;
    std::printf("%-34s closest without avoidance %5.2f m, with it %5.2f m\n", e.name.c_str(), blind_m, kept_m);
  }
}

TEST(EncounterMemory, ASideFollowsItsNeighbourThroughTheMatchAndEndsWithIt) {
  EncounterMemory m;
  m.next_period(2);
  EXPECT_EQ(m.side(0), 0);
  m.keep(1, -1);
  EXPECT_EQ(m.side(1), -1);
  // Next period the list is reordered: the old neighbour 1 is now 0.
  m.next_period(3);
  m.inherit(0, 1);
  m.inherit(1, 0);
  m.inherit(2, -1);
  EXPECT_EQ(m.side(0), -1);
  EXPECT_EQ(m.side(1), 0);
  EXPECT_EQ(m.side(2), 0);
  // A match past the previous list remembers nothing; a forgotten side is gone.
  m.next_period(1);
  m.inherit(0, 5);
  EXPECT_EQ(m.side(0), 0);
  m.keep(0, 1);
  m.forget(0);
  m.next_period(1);
  m.inherit(0, 0);
  EXPECT_EQ(m.side(0), 0);
  // A period without neighbours ends every encounter.
  m.keep(0, 1);
  m.clear();
  m.next_period(1);
  m.inherit(0, 0);
  EXPECT_EQ(m.side(0), 0);
}

// The law keeps the side it took when the neighbour became a threat, though
// the constant-velocity closest approach swaps sides every period.
TEST(EncounterAvoidance, KeepsTheSideOfAnEncounterWhileCIsSwappingSides) {
  Avoidance a(AvoidanceParams{});
  double first_rad = 0.0;
  for (int k = 0; k < 6; ++k) {
    // Closing head-on from 15 m, passing 3 cm to the left, then to the right, ...
    const double c_m = (k % 2 == 0 ? 0.03 : -0.03);
    NeighbourTrack q{{15.0 - 0.4 * k, c_m}, {-4.0, 0.0}, true, k == 0 ? -1 : 0};
    const auto cmd = a.step(Eigen::Vector2d::Zero(), 0.0, &q, 1);
    ASSERT_TRUE(cmd);
    if (k == 0) first_rad = cmd->heading_rad;
    EXPECT_LT(first_rad, 0.0);  // c to port: turn to starboard
    EXPECT_NEAR(wrap_angle_rad(cmd->heading_rad - first_rad), 0.0, deg_to_rad(45.0)) << "period " << k;
  }
  // Opening: the encounter is over, and a new one takes its side afresh.
  NeighbourTrack opening{{5.5, 0.03}, {4.0, 0.0}, true, 0};
  EXPECT_FALSE(a.step(Eigen::Vector2d::Zero(), 0.0, &opening, 1));
  NeighbourTrack again{{15.0, -0.03}, {-4.0, 0.0}, true, 0};
  EXPECT_GT(a.step(Eigen::Vector2d::Zero(), 0.0, &again, 1)->heading_rad, 0.0);
}

// Closing head-on from 15 m, c first 0.1 m to port, then 0.3 m to starboard
// (less than kSideSwitchM: the side taken is held), then 0.8 and 1.2 m to
// starboard: clearly the other side, which both vehicles of the pair take in
// the same period and widen. Held instead, the pair would cross each other's
// track to pass on the old side, as in run 572 of swarm3_coop_own (4.63 m,
// tests/scenarios/end_to_end_test.cpp).
TEST(EncounterAvoidance, TakesThePredictedSideOnceCLiesClearlyOnTheOtherSide) {
  Avoidance a(AvoidanceParams{}), b(AvoidanceParams{});
  const double offsets_m[] = {0.1, -0.3, -0.8, -1.2};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d d(15.0 - 0.4 * k, offsets_m[k]), w(-4.0, 0.0);
    const NeighbourTrack b_seen_by_a{d, w, true, k == 0 ? -1 : 0};
    const NeighbourTrack a_seen_by_b{-d, -w, true, k == 0 ? -1 : 0};
    const auto ea = a.step(Eigen::Vector2d::Zero(), 0.0, &b_seen_by_a, 1);
    const auto eb = b.step(Eigen::Vector2d::Zero(), kPi, &a_seen_by_b, 1);
    ASSERT_TRUE(ea && eb) << "period " << k;
    EXPECT_NEAR(std::abs(wrap_angle_rad(ea->heading_rad - eb->heading_rad)), kPi, 1e-12) << "period " << k;
    // b passes on a's port side (a heads south) while the first side holds, then on its starboard side.
    EXPECT_EQ(std::sin(ea->heading_rad) < 0.0, k < 2) << "period " << k;
    EXPECT_EQ(a.memory().side(0), k < 2 ? 1 : -1) << "period " << k;
    EXPECT_EQ(b.memory().side(0), a.memory().side(0)) << "period " << k;
  }
  // Widened on the new side: straight away from the predicted pass.
  EXPECT_NEAR(a.step(Eigen::Vector2d::Zero(), 0.0, std::array<NeighbourTrack, 1>{{{{12.0, -1.5}, {-4.0, 0.0}, true, 0}}}.data(), 1)
                  ->heading_rad,
              0.5 * kPi, 1e-12);
}

// A neighbour closing nearly head-on while in a turn (radius 20 m, to its
// port): its path curves across ours, so the predicted pass sweeps from our
// port side to starboard. Fed as the agent feeds it (positions at the end of
// each 0.1 s period, velocities from their differences; we fly straight
// east at 2 m/s), the escape stays on the side taken at the first threat.
TEST(EncounterAvoidance, KeepsItsSideWhileATurningNeighbourSweepsThePassAcross) {
  Avoidance a(AvoidanceParams{});
  const double period_s = 0.1, r_m = 20.0;
  auto own = [](double t_s) -> Eigen::Vector2d { return Eigen::Vector2d(2.0 * t_s, 0.0); };
  // Starts at (24, 3) heading west, the turn centre to its port (south); c
  // crosses from port to starboard at about 16 m.
  auto neighbour = [&](double t_s) -> Eigen::Vector2d {
    const double phi = 0.5 * kPi + 2.0 * t_s / r_m;
    return Eigen::Vector2d(24.0, 3.0 - r_m) + r_m * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  };
  int side = 0, threats = 0, c_swaps = 0, last_c_side = 0;
  for (int k = 1; k < 80; ++k) {
    const double t = k * period_s;
    const Eigen::Vector2d d = neighbour(t) - own(t);
    const Eigen::Vector2d w = ((neighbour(t) - neighbour(t - period_s)) - (own(t) - own(t - period_s))) / period_s;
    if (d.norm() < AvoidanceParams{}.min_separation_m || d.dot(w) >= 0.0) break;
    const int c_side = d.x() * w.y() - d.y() * w.x() > 0.0 ? 1 : -1;
    c_swaps += last_c_side != 0 && c_side != last_c_side;
    last_c_side = c_side;
    NeighbourTrack q{d, w, true, k == 1 ? -1 : 0};
    const auto cmd = a.step(Eigen::Vector2d::Zero(), 0.0, &q, 1);
    if (!cmd) continue;
    ++threats;
    const int cmd_side = std::sin(cmd->heading_rad) > 0.0 ? 1 : -1;  // north (port) or south
    if (side == 0) side = cmd_side;
    EXPECT_EQ(cmd_side, side) << "t = " << t << " s";
  }
  EXPECT_GT(threats, 10);
  EXPECT_EQ(c_swaps, 1);  // the geometry does sweep the pass across
}

}  // namespace
}  // namespace plume::vehicles
