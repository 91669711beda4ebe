#pragma once
// The cooperative declarator: SIZ_F (paper, eq. 7) over the swarm's LCDPs —
// the vehicle's own and those its neighbours published, as the world
// forwarded them (VehicleAgent::add_swarm_lcdp) — ordered by the up-flow
// direction this vehicle measures now. p1 is the most up-flow LCDP any
// vehicle recorded; it declares p1 when more than n_min LCDPs of the swarm lie
// within ε_F of it, they come from at least min_vehicles vehicles and at
// least after_front of them arrived after p1. With several vehicles cycling
// near the source the zone fills several times faster than one vehicle's —
// often before the swarm's front has reached the source: while the front
// moves up, p1 is nearly always the newest LCDP, so asking for LCDPs after
// it waits until the front stands (README "Swarm").
#include "vehicles/declarator.h"
#include "vehicles/siz_f.h"

namespace plume::vehicles {

struct SwarmSizFParams {
  double epsilon_m = 6.0;  // ε_F, zone radius (paper: 6 m), bounds (0, 100]
  int n_min = 6;           // declare only if MORE than n_min LCDPs are in the zone, bounds [0, 1000]
  int min_vehicles = 1;    // ... recorded by at least this many vehicles, bounds [1, 33]
  // ... of which at least this many arrived after p1 (the front stood while
  // the swarm came back to it), bounds [0, 1000]
  int after_front = 0;
};

class SwarmSizF final : public Declarator {
 public:
  // The most vehicles a zone is counted for (VehicleAgent::kMaxNeighbours + itself).
  static constexpr int kMaxVehicles = 33;

  explicit SwarmSizF(const SwarmSizFParams& params) : params_(params) {}
  std::string_view name() const override { return "swarm_siz_f"; }
  bool reads_swarm_lcdps() const override { return true; }
  std::optional<DeclaredPoint> evaluate(const LcdpQueue& swarm_queue) const override;

 private:
  SwarmSizFParams params_;
};

}  // namespace plume::vehicles
