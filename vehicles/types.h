#pragma once
// Value types exchanged between the agent and whoever drives it (the vehicle
// component, the runner, tests). World frame: x east, y north, angles
// counter-clockwise from +x, radians.
#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace plume::vehicles {

// Pose of the vehicle at one world step.
struct Pose {
  double t_s = 0.0;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
};

// What the world measured at one pose. flow_measured_mps points where the
// water moves TO (so up-flow is its opposite).
struct Sample {
  double t_s = 0.0;
  bool detected = false;
  double concentration = 0.0;
  Eigen::Vector2d flow_measured_mps = Eigen::Vector2d::Zero();
};

// The command the behaviors hand to the autopilots for one control period.
struct Command {
  double heading_rad = 0.0;
  double speed_mps = 0.0;
};

// A last chemical detection point: the pose of the last detected sample when
// Maintain-Plume hands over to Reacquire-Plume, and the measured flow
// direction (where the water goes) at that sample.
struct Lcdp {
  double t_s = 0.0;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  double flow_direction_rad = 0.0;
  std::uint32_t index = 0;  // 0, 1, 2, ... in the order recorded
  // Where the Maintain-Plume episode that ended here began: 0 in Find-Plume,
  // 1..3 on that cloverleaf leaf (a re-contact during Reacquire-Plume).
  std::uint8_t contact_leaf = 0;
  // Who recorded it, in a swarm queue: 0 this vehicle, else the publishing
  // vehicle's vehicle_key(id) (vehicles/vehicle_key.h), so a cooperative
  // declarator can count distinct vehicles.
  std::uint32_t vehicle_key = 0;
};

// A source declaration. declarator names a static string (the declarator's
// name()), so it stays valid for the life of the program.
struct Declaration {
  std::string_view declarator;
  double t_s = 0.0;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  std::uint32_t lcdps_used = 0;
};

}  // namespace plume::vehicles
