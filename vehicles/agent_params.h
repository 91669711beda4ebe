#pragma once
// Every parameter of one vehicle agent, grouped by the unit that uses it.
// Defaults, units and sources: vehicles/README.md; bounds:
// scenarios/scenario.schema.json, which validate() follows.
#include <Eigen/Geometry>
#include <cstdint>

#include "vehicles/autopilot.h"
#include "vehicles/avoidance.h"
#include "vehicles/cooperation.h"
#include "vehicles/find_plume.h"
#include "vehicles/maintain_plume.h"
#include "vehicles/reacquire_plume.h"
#include "vehicles/remus_dynamics.h"
#include "vehicles/return_home.h"
#include "vehicles/siz_f.h"
#include "vehicles/siz_t.h"

namespace plume::vehicles {

struct AgentParams {
  RemusParams dynamics;
  AutopilotParams autopilot;
  FindPlumeParams find_plume;
  MaintainPlumeParams maintain_plume;
  ReacquirePlumeParams reacquire_plume;
  ReturnHomeParams return_home;
  AvoidanceParams avoidance;  // above every other behavior; acts only with neighbours given
  SizTParams siz_t;
  SizFParams siz_f;
  CooperationParams cooperation;  // swarms: the cooperative declarator and coordinated search
  // Advect the vehicle by the current, estimated as the latest filtered
  // measured flow (off in the paper profile: its 2 m/s flow equals top speed).
  bool advect_by_current = false;
  // Time constant of an optional first-order filter on the measured flow
  // vector that the behaviors steer by; 0 (the paper: eqs. 1-2 use the
  // measured w_d(t)) uses each latest sample as it is. Bounds [0, 10].
  double flow_filter_time_constant_s = 0.0;
};

// The mission one agent flies.
struct MissionContext {
  Eigen::Vector2d home_m = Eigen::Vector2d::Zero();
  double t_start_s = 0.0;
  double t_max_s = 1000.0;  // the mission ends at t_start_s + t_max_s (paper: 1000 s)
  Eigen::AlignedBox2d area_m{Eigen::Vector2d(0.0, -50.0), Eigen::Vector2d(100.0, 50.0)};
  // vehicle_key(id) (vehicle_key.h), the key its LCDPs carry to the others:
  // its rank when vehicles take turns (cooperation.cloverleaf_turns).
  std::uint32_t vehicle_key = 0;
};

// Throws std::invalid_argument naming the first parameter out of its bounds
// (those of scenarios/scenario.schema.json) or speed_command_max_mps above
// dynamics.speed_max_mps.
void validate(const AgentParams& params);

}  // namespace plume::vehicles
