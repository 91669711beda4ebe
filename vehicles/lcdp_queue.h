#pragma once
// The LCDP priority queue (paper, section III and Fig. 4). LCDPs are kept in
// two orders:
//  * by time: arrival order, which is time order because LCDPs are recorded
//    one after another (an array sorted by time is a valid heap; push is O(1));
//  * by the CURRENT up-flow direction: a binary max-heap over the projection
//    of each point onto -flow (the up-flow unit vector). Insertion is
//    O(log n); because the flow turns, set_flow_direction() re-heapifies from
//    the new direction (O(n)) whenever it changes, so the top is always the
//    most up-flow point under the flow as measured now.
// Ties in the up-flow key go to the more recent LCDP (it carries the fresher
// information). Capacity is reserved up front: no allocation in steady state.
// The queue also sums the unit vectors of its LCDPs' flow directions (each
// measured at that LCDP's last detection), so the mean flow over the LCDPs
// is O(1) (the cooperative declarator's up-flow, swarm_siz_f_mean_flow.h).
#include <cstddef>
#include <vector>

#include "vehicles/types.h"

namespace plume::vehicles {

class LcdpQueue {
 public:
  static constexpr std::size_t kDefaultCapacity = 4096;

  // time_ordered = false: a queue of LCDPs from several vehicles, kept in
  // arrival order, which need not be time order (the swarm queue).
  explicit LcdpQueue(std::size_t capacity = kDefaultCapacity, bool time_ordered = true);

  // Appends an LCDP (its index must be the next one: 0, 1, 2, ...). O(log n).
  void push(const Lcdp& lcdp);
  // No room left without allocating (push() would grow the storage).
  bool full() const { return by_time_.size() == by_time_.capacity(); }
  void clear();

  std::size_t size() const { return by_time_.size(); }
  bool empty() const { return by_time_.empty(); }

  // Arrival order: i = 0 is the most recent LCDP (in a time-ordered queue, the latest).
  const Lcdp& most_recent(std::size_t i) const;
  // Arrival (= time) order, oldest first.
  const std::vector<Lcdp>& by_time() const { return by_time_; }

  // Sets the current measured flow direction (where the water goes to) and
  // re-heapifies the up-flow order if it changed.
  void set_flow_direction(double flow_direction_rad);
  double flow_direction_rad() const { return flow_direction_rad_; }
  // Projection of p onto the current up-flow unit vector (-flow), metres.
  double upflow_key_m(const Eigen::Vector2d& p_m) const { return upflow_unit_.dot(p_m); }
  // The most up-flow LCDP under the current flow direction (heap top). Requires !empty().
  const Lcdp& most_upflow() const;
  // Circular mean of the LCDPs' flow directions, atan2(Σ sin θ_i, Σ cos θ_i);
  // the current flow direction if the queue is empty or the sum vanishes.
  double mean_flow_direction_rad() const;
  // The whole queue in current up-flow order, most up-flow first (for figures
  // and tests; sorts a copy into out).
  void upflow_order(std::vector<Lcdp>& out) const;

 private:
  bool upflow_less(std::uint32_t a, std::uint32_t b) const;  // heap comparator on indices
  void reheapify();

  bool time_ordered_ = true;
  std::vector<Lcdp> by_time_;
  std::vector<std::uint32_t> upflow_heap_;  // indices into by_time_
  std::vector<double> upflow_keys_m_;       // upflow_key_m() of each LCDP under the current flow
  double flow_direction_rad_ = 0.0;
  Eigen::Vector2d flow_unit_sum_ = Eigen::Vector2d::Zero();  // Σ (cos θ_i, sin θ_i), arrival order
  Eigen::Vector2d upflow_unit_ = Eigen::Vector2d(-1.0, 0.0);
};

}  // namespace plume::vehicles
