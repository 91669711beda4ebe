#pragma once
// A source declarator reads the LCDP queue and says whether (and where) it
// would declare the source now. Declarators are pure and stateless; the agent
// keeps "each declares once" (it stops asking one after it has declared).
// A rule may depend on the time of the evaluation (evaluate_at), never on
// what it was asked before.
// New declarators plug in beside SIZ_T and SIZ_F by implementing this.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string_view>

#include "vehicles/lcdp_queue.h"

namespace plume::vehicles {

struct DeclaredPoint {
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  std::uint32_t lcdps_used = 0;  // how many LCDPs the declaration rests on
};

class Declarator {
 public:
  virtual ~Declarator() = default;
  // Stable name for the wire and the scorer (e.g. "siz_t"); points at static storage.
  virtual std::string_view name() const = 0;
  // The queue's up-flow order reflects the current flow direction when called.
  virtual std::optional<DeclaredPoint> evaluate(const LcdpQueue& queue) const = 0;
  // The same at time t_s (the clock of the LCDPs' t_s), for a rule that looks
  // at how old the LCDPs are; the agent calls this one. By default the time
  // is not needed.
  virtual std::optional<DeclaredPoint> evaluate_at(const LcdpQueue& queue, double t_s) const {
    (void)t_s;
    return evaluate(queue);
  }
  // true: evaluate() is given the swarm's queue (the vehicle's own LCDPs and
  // those its neighbours published) instead of the vehicle's own.
  virtual bool reads_swarm_lcdps() const { return false; }
};

}  // namespace plume::vehicles
