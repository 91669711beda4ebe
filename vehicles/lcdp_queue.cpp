#include "vehicles/lcdp_queue.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace plume::vehicles {

LcdpQueue::LcdpQueue(std::size_t capacity, bool time_ordered) : time_ordered_(time_ordered) {
  by_time_.reserve(capacity);
  upflow_heap_.reserve(capacity);
  upflow_keys_m_.reserve(capacity);
}

void LcdpQueue::clear() {
  by_time_.clear();
  upflow_heap_.clear();
  upflow_keys_m_.clear();
  flow_unit_sum_.setZero();
}

void LcdpQueue::push(const Lcdp& lcdp) {
  assert(lcdp.index == by_time_.size() && "LCDP indices must count 0, 1, 2, ...");
  assert((!time_ordered_ || by_time_.empty() || lcdp.t_s >= by_time_.back().t_s) && "LCDPs arrive in time order");
  by_time_.push_back(lcdp);
  flow_unit_sum_ += Eigen::Vector2d(std::cos(lcdp.flow_direction_rad), std::sin(lcdp.flow_direction_rad));
  upflow_keys_m_.push_back(upflow_key_m(lcdp.p_m));
  upflow_heap_.push_back(lcdp.index);
  std::push_heap(upflow_heap_.begin(), upflow_heap_.end(),
                 [this](std::uint32_t a, std::uint32_t b) { return upflow_less(a, b); });
}

const Lcdp& LcdpQueue::most_recent(std::size_t i) const {
  assert(i < by_time_.size());
  return by_time_[by_time_.size() - 1 - i];
}

bool LcdpQueue::upflow_less(std::uint32_t a, std::uint32_t b) const {
  const double ka = upflow_keys_m_[a], kb = upflow_keys_m_[b];
  if (ka != kb) return ka < kb;
  return a < b;  // tie: the more recent (higher index) ranks higher
}

void LcdpQueue::reheapify() {
  std::make_heap(upflow_heap_.begin(), upflow_heap_.end(),
                 [this](std::uint32_t a, std::uint32_t b) { return upflow_less(a, b); });
}

void LcdpQueue::set_flow_direction(double flow_direction_rad) {
  if (flow_direction_rad == flow_direction_rad_) return;
  flow_direction_rad_ = flow_direction_rad;
  upflow_unit_ = Eigen::Vector2d(-std::cos(flow_direction_rad), -std::sin(flow_direction_rad));
  for (std::size_t i = 0; i < by_time_.size(); ++i) upflow_keys_m_[i] = upflow_key_m(by_time_[i].p_m);
  reheapify();
}

const Lcdp& LcdpQueue::most_upflow() const {
  assert(!upflow_heap_.empty());
  return by_time_[upflow_heap_.front()];
}

double LcdpQueue::mean_flow_direction_rad() const {
  if (flow_unit_sum_.squaredNorm() == 0.0) return flow_direction_rad_;
  return std::atan2(flow_unit_sum_.y(), flow_unit_sum_.x());
}

void LcdpQueue::upflow_order(std::vector<Lcdp>& out) const {
  std::vector<std::uint32_t> idx(upflow_heap_);
  std::sort(idx.begin(), idx.end(),
            [this](std::uint32_t a, std::uint32_t b) { return upflow_less(b, a); });
  out.clear();
  for (std::uint32_t i : idx) out.push_back(by_time_[i]);
}

}  // namespace plume::vehicles
