#pragma once
// A source declarator reads the LCDP queue and says whether (and where) it
// would declare the source now. Declarators are pure and stateless; the agent
// keeps "each declares once" (it stops asking one after it has declared).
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
  // true: evaluate() is given the swarm's queue (the vehicle's own LCDPs and
  // those its neighbours published) instead of the vehicle's own.
  virtual bool reads_swarm_lcdps() const { return false; }
};

}  // namespace plume::vehicles
