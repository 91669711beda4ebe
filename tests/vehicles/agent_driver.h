#pragma once
// Drives a VehicleAgent in lock-step against a sampling function, as the
// world and the vehicle component do.
#include <array>
#include <functional>

#include "vehicles/vehicle_agent.h"

namespace plume::vehicles::testing {

inline constexpr double kDt = 0.01;
inline constexpr int kStepsPerPeriod = 10;

using SampleFn = std::function<Sample(const Pose&)>;

// One control period; returns its poses.
inline std::array<Pose, kStepsPerPeriod> run_period(VehicleAgent& agent, const SampleFn& world) {
  std::array<Pose, kStepsPerPeriod> poses;
  std::array<Sample, kStepsPerPeriod> samples;
  agent.plan_period(kStepsPerPeriod, kDt, poses.data());
  for (int j = 0; j < kStepsPerPeriod; ++j) samples[j] = world(poses[j]);
  agent.absorb(samples.data(), kStepsPerPeriod);
  return poses;
}

// The paper's mission: home (80, -30), the default area and T_max.
inline MissionContext paper_mission() {
  MissionContext m;
  m.home_m = Eigen::Vector2d(80, -30);
  return m;
}

inline Sample quiet_sample(const Pose& p, const Eigen::Vector2d& flow_mps = {2.0, 0.0}) {
  Sample s;
  s.t_s = p.t_s;
  s.flow_measured_mps = flow_mps;
  return s;
}

}  // namespace plume::vehicles::testing
