#pragma once
// Avoidance: the top layer of the behavior stack for swarms. While another
// vehicle within engage_distance_m threatens to come closer than
// pass_distance_m, or already is closer than min_separation_m, it inhibits
// every lower behavior (Find-, Maintain-, Reacquire-Plume, Return-Home) and
// steers clear. It is a heading override for one control period: the mode does
// not change, and detections, LCDPs and declarators go on as before.
//
// Neighbours come as positions only (VehicleAgent::set_neighbours); their
// velocities are estimated from two successive periods. With d = q − p (to the
// neighbour) and w = v_q − v_p (its velocity relative to ours), the closest
// approach at current velocities is
//   t* = −d·w / |w|²,   c = d + w t*   (c ⟂ w: the side it passes on)
// A neighbour is a threat when it is closing (d·w < 0) and |c| < pass_distance_m.
// When it becomes one, the encounter's side s = sign(d × w) — the sense the
// line of sight turns in, the same for both vehicles of a pair, since their
// d and w are exact opposites — goes into the encounter memory
// (encounter_memory.h) and is kept until the neighbour stops closing or
// leaves engage_distance_m, or until c lies kSideSwitchM on the other side
// (then that side is agreed). While c lies on that side the vehicle widens the
// pass, e = −c/|c|, as long as |c| < pass_distance_m; when the prediction
// swaps sides by less (c a few centimetres in a near head-on close, or a neighbour
// whose turn sweeps its predicted pass across) it holds the agreed side:
// e = −s·perp(d/|d|) (across the line of sight, turning it on in sense s),
// tilted away from the neighbour by β = 90° · (engage − |d|) / (engage − min),
// which turns with the bearing, not with the vehicles' velocities. Exactly
// head-on (d × w = 0) both take the sense of a starboard turn, which is one
// sense for both. Closer than min_separation_m: e = −d/|d|. Several threats:
// the directions are summed weighted by (engage_distance_m − |d|), those that
// widen a pass also by its depth max(0.05, 1 − |c|/pass_distance_m), so a
// grazing pass does not cancel the escape from a head-on one;
// θ = atan2(e), v = speed_mps.
// The margins exist because the vehicle cannot turn on the spot (6 m turning
// radius): two vehicles closing head-on at 2 m/s each need about 12 m between
// them to turn apart (vehicles/README.md, "Avoidance").
#include <Eigen/Core>
#include <limits>
#include <optional>

#include "vehicles/encounter_memory.h"
#include "vehicles/types.h"

namespace plume::vehicles {

struct AvoidanceParams {
  bool enabled = true;
  double min_separation_m = 5.0;   // closer than this: straight away, bounds [0.5, 50]
  double pass_distance_m = 10.0;   // closest approach a neighbour may pass at, bounds [0.5, 100]
  double engage_distance_m = 20.0; // neighbours beyond this are ignored, bounds [1, 200]
  double speed_mps = 2.0;          // bounds [0.25, 2.0]
  // Coordination (vehicles/README.md, "Swarm"); both off by default.
  // A closing neighbour whose closest approach lies more than this far ahead
  // is no threat yet; 0: any time ahead. Bounds [0, 60].
  double horizon_s = 0.0;
  // Right of way up-flow: of a pair more than kRightOfWayBandM apart along
  // the up-flow direction, only the down-flow one gives way; the up-flow one
  // (nearer the source, its trace the more valuable) stands on while the
  // neighbour is farther than stand_on_distance_m, then both avoid.
  bool yield_to_upflow = false;
  double stand_on_distance_m = 8.0;  // bounds [0.5, 50]
};

// Up-flow offsets within this band count as side by side: both avoid (the
// two vehicles measure slightly different flows, so near zero they could
// both think themselves the up-flow one).
inline constexpr double kRightOfWayBandM = 2.0;

// An agreed side is held while the closest approach c flickers across, and
// given up for the predicted one once c lies this far on the other side.
// Holding it further makes the pair cross each other's track to pass on it:
// two vehicles turning into a near head-on close (run 572 of
// swarm3_coop_own, results revision 4: c 0.14 m at the threat, then 2–3 m
// on the other side as both turned; held, they closed to 4.63 m). A few
// centimetres (run 80) stay within it. Chosen on 300 runs
// (vehicles/README.md, "Avoidance").
inline constexpr double kSideSwitchM = 0.5;

// One neighbour as avoidance sees it: its position and, when it could be
// estimated, its velocity relative to the vehicle (w = v_q − v_p).
struct NeighbourTrack {
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d relative_velocity_mps = Eigen::Vector2d::Zero();
  bool has_velocity = false;
  // Index of this neighbour in the previous period's list (the match of the
  // velocity estimate), −1 when there is none: its encounter memory.
  int match = -1;
};

class Avoidance {
 public:
  explicit Avoidance(const AvoidanceParams& params) : params_(params) {}
  const AvoidanceParams& params() const { return params_; }
  // The heading override, or nothing when no neighbour is a threat (or
  // avoidance is disabled). p_m is the vehicle's position at the neighbours'
  // time, heading_rad its heading now; upflow_rad the up-flow direction it
  // measures (NaN before its first sample: no right of way).
  // Call once per control period: it moves the encounter memory on.
  std::optional<Command> step(const Eigen::Vector2d& p_m, double heading_rad,
                              const NeighbourTrack* neighbours, int count,
                              double upflow_rad = std::numeric_limits<double>::quiet_NaN());
  // A period in which step() is not called (no neighbours, or mode Done):
  // every encounter ends.
  void forget() { memory_.clear(); }
  const EncounterMemory& memory() const { return memory_; }

 private:
  AvoidanceParams params_;
  EncounterMemory memory_;
};

}  // namespace plume::vehicles
