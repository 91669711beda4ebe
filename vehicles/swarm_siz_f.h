#pragma once
// The cooperative declarator: SIZ_F (paper, eq. 7) over the swarm's LCDPs —
// the vehicle's own and those its neighbours published, as the world
// forwarded them (VehicleAgent::add_swarm_lcdp) — ordered by the up-flow
// direction this vehicle measures now. p1 is the most up-flow LCDP any
// vehicle recorded; it declares p1 when more than n_min LCDPs of the swarm lie
// within ε_F of it. With several vehicles cycling near the source the zone
// fills several times faster than one vehicle's, and the front p1 is the most
// up-flow of more LCDPs, so it lies nearer the source (README "Swarm").
#include "vehicles/declarator.h"
#include "vehicles/siz_f.h"

namespace plume::vehicles {

class SwarmSizF final : public Declarator {
 public:
  explicit SwarmSizF(const SizFParams& params) : siz_f_(params) {}
  std::string_view name() const override { return "swarm_siz_f"; }
  bool reads_swarm_lcdps() const override { return true; }
  std::optional<DeclaredPoint> evaluate(const LcdpQueue& swarm_queue) const override {
    return siz_f_.evaluate(swarm_queue);
  }

 private:
  SizF siz_f_;
};

}  // namespace plume::vehicles
