#pragma once
// Reacquire-Plume (paper, eq. 3 and Fig. 2b): a cloverleaf around the most
// recent LCDP c. Axis: the up-flow unit w (opposite the flow measured at the
// LCDP) and the unit n across it toward the side m = ±1 flown first. Three
// leaves, each a loop from c through two tips and back to c:
//   leaf 1 (side m), leaf 2 (side −m): cross-flow excursions on the up-flow
//     side, tips at L from c and at α ∓ δ from w (α = leaf axis, δ = half
//     width); the tip nearer up-flow first, so the return leg to c runs across
//     the flow and the turn onto the next leaf stays up-flow of c;
//   leaf 3: down-flow along the centreline, tips at L₃ from c and ±δ₃ about
//     −w, out on side m and back on side −m, so it ends running up-flow into c.
// Fig. 2b: "Leaves 1 and 2 (upper left and lower left) ... significant
// cross-flow excursions ... Leaf 3 is aligned with the plume centerline in the
// down-flow direction", and after overshooting the source the vehicle
// "usually re-contacts the plume on Leaf 3 ... since leaves 1 and 2 may be
// up-flow from the LCDP" (section III).
// The heading autopilot follows each subgoal with eq. (3):
//   θ = atan2(y_i − y_c, x_i − x_c), v = v_c
// A subgoal counts as reached within capture_radius_m or once the vehicle has
// passed the line through it perpendicular to the leg that leads to it (the
// turning radius can make a close subgoal unreachable otherwise). N_re
// cloverleafs in a row without a detection end the behavior.
// Side m: with alternate_sides, it flips at every cloverleaf (the first of an
// episode takes the side opposite to the last one flown); otherwise the first
// cloverleaf of an episode goes first to the side of c away from the vehicle
// and its repetitions keep that side. Either removes the one-sided bias of a
// fixed order (docs/tuning.md).
#include <Eigen/Core>
#include <array>

#include "vehicles/angles.h"
#include "vehicles/replaceable_behaviors.h"
#include "vehicles/types.h"

namespace plume::vehicles {

struct ReacquirePlumeParams {
  double speed_mps = 2.0;                               // v_c, bounds [0.25, 2.0]
  double leaf_length_m = 15.0;                          // L (leaves 1, 2), bounds [2, 100]
  double leaf_half_width_rad = deg_to_rad(25.0);        // δ, bounds [0, pi/4]
  double leaf_axis_from_upflow_rad = deg_to_rad(35.0);  // α, bounds [0, pi/2]
  double down_leaf_length_m = 15.0;                     // L₃ (leaf 3), bounds [2, 100]
  double down_leaf_half_width_rad = deg_to_rad(30.0);   // δ₃, bounds [0, pi/4]
  bool alternate_sides = true;                          // see above
  double capture_radius_m = 2.0;                        // bounds [0.1, 20]
  int repetitions = 2;                                  // N_re, bounds [1, 20]
};

struct CloverleafState {
  static constexpr int kLeaves = 3;
  static constexpr int kSubgoalsPerLeaf = 3;
  static constexpr int kSubgoals = kLeaves * kSubgoalsPerLeaf;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double upflow_rad = 0.0;  // w, from the flow measured at the LCDP
  int side = 1;             // m: +1 leaf 1 left of up-flow, −1 right
  std::array<Eigen::Vector2d, kSubgoals> subgoals_m{};
  Eigen::Vector2d leg_start_m = Eigen::Vector2d::Zero();  // where the current leg began
  int subgoal = 0;      // index into subgoals_m
  int repetition = 0;   // completed cloverleafs
  // 1, 2 or 3: the leaf the current leg belongs to (its outbound leg from c included).
  int leaf() const { return subgoal / kSubgoalsPerLeaf + 1; }
};

class ReacquirePlume {
 public:
  explicit ReacquirePlume(const ReacquirePlumeParams& params) : params_(params) {}
  const ReacquirePlumeParams& params() const { return params_; }
  // Lays out the cloverleaf around the LCDP; vehicle_m is where the first leg
  // starts; previous_side is the side m of the last cloverleaf flown (0: none).
  CloverleafState start(const Lcdp& lcdp, const Eigen::Vector2d& vehicle_m, int previous_side) const;
  // Moves on past every subgoal already reached (counting finished cloverleafs).
  void advance(const Eigen::Vector2d& vehicle_m, CloverleafState& state) const;
  // advance(), then eq. (3) toward the current subgoal.
  Command step(const Eigen::Vector2d& vehicle_m, CloverleafState& state) const;
  bool finished(const CloverleafState& state) const {
    return state.repetition >= params_.repetitions;
  }

 private:
  void lay_out(CloverleafState& state) const;
  bool reached(const Eigen::Vector2d& vehicle_m, const CloverleafState& state) const;
  ReacquirePlumeParams params_;
};

// The built-in Reacquire-Plume layer: the cloverleaf behind the replaceable interface.
class CloverleafReacquire final : public ReacquireBehavior {
 public:
  explicit CloverleafReacquire(const ReacquirePlumeParams& params) : cloverleaf_(params) {}
  void start(const Lcdp& lcdp, const Eigen::Vector2d& vehicle_m, int previous_side) override {
    state_ = cloverleaf_.start(lcdp, vehicle_m, previous_side);
  }
  void advance(const Eigen::Vector2d& vehicle_m) override { cloverleaf_.advance(vehicle_m, state_); }
  Command step(const Eigen::Vector2d& vehicle_m) override { return cloverleaf_.step(vehicle_m, state_); }
  bool finished() const override { return cloverleaf_.finished(state_); }
  int side() const override { return state_.side; }
  int leaf() const override { return state_.leaf(); }
  const CloverleafState& state() const { return state_; }

 private:
  ReacquirePlume cloverleaf_;
  CloverleafState state_;
};

}  // namespace plume::vehicles
