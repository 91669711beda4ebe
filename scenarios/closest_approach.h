#pragma once
// Closest approach in a swarm: per vehicle, the smallest distance in the plane
// to any other vehicle at the same world step — the positions the world
// samples (each vehicle's planned poses of a period), so the in-process loop
// and the bus recorder, fed the same poses, give the same figure. Pure.

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace plume::scenarios {

class ClosestApproach {
 public:
  explicit ClosestApproach(std::size_t vehicles) : min_m_(vehicles, std::numeric_limits<double>::infinity()) {}

  // Vehicles a and b (a != b) passed track_a[j] and track_b[j] at the same
  // world step, j < n. No allocation.
  void observe_pair(std::size_t a, std::size_t b, const Eigen::Vector2d* track_a, const Eigen::Vector2d* track_b,
                    std::size_t n);

  // Vehicle v's closest approach to any other vehicle; absent if it never
  // shared a world step with one.
  std::optional<double> of(std::size_t v) const;

 private:
  std::vector<double> min_m_;
};

}  // namespace plume::scenarios
