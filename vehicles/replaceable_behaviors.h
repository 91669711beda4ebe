#pragma once
// The two layers of the behavior stack a study may replace by name
// (scenario "behaviors": {"find_plume": {"name": ..., "params": {...}}}):
// the search before any contact (Find-Plume) and the search around the latest
// LCDP after a loss (Reacquire-Plume). The agent keeps the subsumption logic
// (which layer is active, when the modes change); a layer only turns the
// vehicle's situation into a command. The built-ins (ZigZagFindPlume,
// CloverleafReacquire) implement these; so does a user's replacement.
// Both are called once per control period: keep them free of allocation.
#include <Eigen/Geometry>

#include "vehicles/types.h"

namespace plume::vehicles {

class FindPlumeBehavior {
 public:
  virtual ~FindPlumeBehavior() = default;
  // A new search from p_m: at the first measured flow, and again after every
  // Reacquire-Plume that ended without a contact.
  virtual void start(const Eigen::Vector2d& p_m, double upflow_rad, const Eigen::AlignedBox2d& area_m) = 0;
  // The command for this control period.
  virtual Command step(const Eigen::Vector2d& p_m, double upflow_rad, const Eigen::AlignedBox2d& area_m) = 0;
};

class ReacquireBehavior {
 public:
  virtual ~ReacquireBehavior() = default;
  // A new search around `lcdp` (the LCDP just recorded), from vehicle_m;
  // previous_side is side() of the last search flown (0: none yet).
  virtual void start(const Lcdp& lcdp, const Eigen::Vector2d& vehicle_m, int previous_side) = 0;
  // After each period's samples: moves the search on (subgoals reached).
  virtual void advance(const Eigen::Vector2d& vehicle_m) = 0;
  // The command for this control period.
  virtual Command step(const Eigen::Vector2d& vehicle_m) = 0;
  // True once the search gave up; the agent goes back to Find-Plume.
  virtual bool finished() const = 0;
  // +1 / -1: the side across the flow flown first (handed to the next start()).
  virtual int side() const = 0;
  // 1, 2, ...: the part being flown, recorded as Lcdp::contact_leaf of a
  // re-contact (the cloverleaf's leaf); 0 if the search has no parts.
  virtual int leaf() const = 0;
};

}  // namespace plume::vehicles
