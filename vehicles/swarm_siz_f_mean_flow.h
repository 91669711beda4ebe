#pragma once
// The cooperative SIZ_F ordered by the swarm's mean flow: SIZ_F (paper,
// eq. 7) over the swarm's LCDPs, with "most up-flow" taken along the circular
// mean of the LCDPs' own flow directions (each measured at that LCDP's last
// detection, LcdpQueue::mean_flow_direction_rad) instead of along the flow
// this vehicle measures at the moment it evaluates:
//   θ̄ = atan2(Σ sin θ_i, Σ cos θ_i),  u = −(cos θ̄, sin θ̄),
//   p1 = argmax_i u·p_i (ties: the more recent),
// and it declares p1 when more than n_min of the swarm's LCDPs lie within ε_F
// of p1 (eq. 7's survivors). Why: the meander swings the flow at a vehicle by
// 20–70° within half a minute, and under such a swing SIZ_F's p1 is an LCDP
// to the side of the plume, often on a cluster metres down-flow of the
// source; the plume's axis near the source follows the flow averaged over
// the time its LCDPs were made. On 300 runs of swarm3_coop (ε_F 6 m, N_min 4
// for both) this cut the mean first-declaration error from 1.92 m to 1.42 m
// and the runs beyond 5 m from 32 to 16 (README "Swarm").
#include <limits>

#include "vehicles/declarator.h"

namespace plume::vehicles {

struct SwarmSizFMeanFlowParams {
  double epsilon_m = 6.0;  // ε_F, zone radius (paper: 6 m), bounds (0, 100]
  int n_min = 6;           // declare only if MORE than n_min LCDPs are in the zone, bounds [0, 1000]
};

// The rule over the LCDPs last detected at or before detected_by_t_s (every
// LCDP by default): their front p1 along their mean flow (lcdp_front.h) and
// its zone, declared if more than n_min of those LCDPs lie within epsilon_m.
std::optional<DeclaredPoint> mean_flow_zone(const LcdpQueue& queue, double epsilon_m, int n_min,
                                            double detected_by_t_s = std::numeric_limits<double>::infinity());

class SwarmSizFMeanFlow final : public Declarator {
 public:
  explicit SwarmSizFMeanFlow(const SwarmSizFMeanFlowParams& params) : params_(params) {}
  std::string_view name() const override { return "swarm_siz_f_mean_flow"; }
  bool reads_swarm_lcdps() const override { return true; }
  std::optional<DeclaredPoint> evaluate(const LcdpQueue& swarm_queue) const override;

 private:
  SwarmSizFMeanFlowParams params_;
};

}  // namespace plume::vehicles
