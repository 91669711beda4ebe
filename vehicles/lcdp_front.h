#pragma once
// The swarm's front for the cooperative declarators: the most up-flow LCDP
// along the circular mean of the LCDPs' own flow directions (each measured at
// that LCDP's last detection),
//   θ̄ = atan2(Σ sin θ_i, Σ cos θ_i),  u = −(cos θ̄, sin θ̄),
//   p1 = argmax_i u·p_i (ties: the later in arrival order, as in the queue's heap).
// Why the mean flow and not the flow measured now: swarm_siz_f_mean_flow.h.
#include <limits>

#include "vehicles/lcdp_queue.h"

namespace plume::vehicles {

// Over the whole queue (θ̄ from the queue's running sum). Requires !queue.empty().
const Lcdp& mean_flow_front(const LcdpQueue& queue);

// Over the LCDPs last detected at or before detected_by_t_s only (θ̄ and p1 of
// that subset); nullptr if there is none (or their flow directions cancel).
const Lcdp* mean_flow_front_detected_by(const LcdpQueue& queue, double detected_by_t_s);

}  // namespace plume::vehicles
