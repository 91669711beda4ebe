#pragma once
// The cooperative SIZ_F with a confirmed zone: swarm_siz_f_mean_flow's rule
// (SIZ_F's eq. 7 over the swarm's LCDPs, p1 the front along their mean flow,
// lcdp_front.h), declared only once the zone is confirmed, by either
//  * time: the same rule already holds over the LCDPs last detected at least
//    confirm_s ago (their own mean flow, front and zone), or
//  * a core: at least core_n LCDPs (p1 included) lie within core_m of p1.
// It declares the current p1. Why: the swarm's first zone is often a cluster
// 2–5 m down-flow of the source, where the narrow near-source plume slips
// away from the vehicles, and the swarm's later LCDPs move p1 up-flow; the
// time confirmation lets them, and a tight core is the mark of the source
// itself, which a down-flow cluster seldom shows (README "Swarm": measured
// on the LCDP streams of 1000 runs, scripts/cooperative_rules.py).
#include "vehicles/declarator.h"

namespace plume::vehicles {

struct SwarmSizFConfirmedParams {
  double epsilon_m = 7.0;  // ε_F, zone radius, bounds (0, 100]
  int n_min = 4;           // declare only if MORE than n_min LCDPs are in the zone, bounds [0, 1000]
  double confirm_s = 60.0; // the zone must already hold over LCDPs this old, bounds [0, 1000]
  double core_m = 1.0;     // core radius about p1, bounds (0, 100]
  int core_n = 3;          // LCDPs in the core that confirm at once (0: never), bounds [0, 1000]
};

class SwarmSizFConfirmed final : public Declarator {
 public:
  explicit SwarmSizFConfirmed(const SwarmSizFConfirmedParams& params) : params_(params) {}
  std::string_view name() const override { return "swarm_siz_f_confirmed"; }
  bool reads_swarm_lcdps() const override { return true; }
  // Without a time: as at the newest LCDP's last detection.
  std::optional<DeclaredPoint> evaluate(const LcdpQueue& swarm_queue) const override;
  std::optional<DeclaredPoint> evaluate_at(const LcdpQueue& swarm_queue, double t_s) const override;

 private:
  SwarmSizFConfirmedParams params_;
};

}  // namespace plume::vehicles
