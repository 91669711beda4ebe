#pragma once
// Checks on every sample a component receives from the bus, before it is used:
// finite numbers, positions inside the operation area plus a margin, one pose
// per world step of the period, the period that was asked, times inside the
// run, ids and declarator names the scenario knows, bounded sequence lengths.
// Pure functions over the generated wire types: no bus, no I/O. The world
// service (what vehicles send it) and the scorer (what everyone sends it)
// check the same fields against the same limits, so both use this one file;
// the limits come from RunInfo, which both know.
//
// Each check returns nothing for a good sample, or a reason that names the
// field, its value and what was expected, e.g.
//   "VehicleState.poses[3].x_m = nan: expected a finite number".
// The good path does not allocate (the world checks a state every period).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/PlumeSnapshot.h"
#include "plume_msgs/msg/RunInfo.h"
#include "plume_msgs/msg/RunStatus.h"
#include "plume_msgs/msg/SensorReading.h"
#include "plume_msgs/msg/SourceDeclaration.h"
#include "plume_msgs/msg/VehicleAnnounce.h"
#include "plume_msgs/msg/VehicleState.h"

namespace plume::world {

using Reason = std::optional<std::string>;

struct KnownVehicle {
  std::string id;
  std::vector<std::string> declarators;  // e.g. {"siz_t", "siz_f"}
};

struct SampleLimits {
  std::string run_id;
  double x_min_m = 0.0, x_max_m = 0.0, y_min_m = 0.0, y_max_m = 0.0;  // operation area
  // Positions may lie this far outside the area: a vehicle may overshoot a
  // border, but one farther off than the area is wide has no plume to sense
  // and is no vehicle of this run.
  double margin_m = 0.0;
  double dt_s = 0.0;
  std::uint32_t steps_per_period = 0;
  double t_start_s = 0.0;     // simulated time of period 0
  double t_end_s = 0.0;       // latest time a sample of this run may carry
  std::uint32_t max_period = 0;  // last period the world can ask for
  double max_speed_mps = 50.0;   // far above any AUV; a larger value is a lie
  std::vector<KnownVehicle> vehicles;
};

// The limits of a run as RunInfo states them, with the scenario's vehicles.
// The margin is the larger side of the area; the run may last one period past
// T_max (the world's end-of-mission guard) plus one period of slack.
SampleLimits sample_limits(const plume_msgs::msg::RunInfo& info, std::vector<KnownVehicle> vehicles);

// RunInfo itself, as a vehicle or the scorer receives it: the run asked for,
// finite positive times, an ordered area, 1..1000 steps per period.
Reason check_run_info(const plume_msgs::msg::RunInfo& info, const std::string& expected_run_id);

// Native and foreign vehicles must be scenario vehicles of this run;
// observers ("observer") may use any id.
Reason check_vehicle_announce(const plume_msgs::msg::VehicleAnnounce& a, const SampleLimits& limits);

// A vehicle's answer, on its own: known id, a period the run can have, t_s
// at that period's start, a finite speed below max_speed_mps, a known mode,
// and exactly steps_per_period poses one world step apart from t_s (none
// once mission_complete), each finite and inside the area plus the margin.
Reason check_vehicle_state(const plume_msgs::msg::VehicleState& s, const SampleLimits& limits);
// ... and as the answer to the period the world asked for.
Reason check_answer_period(const plume_msgs::msg::VehicleState& s, std::uint32_t asked_period);

Reason check_lcdp_event(const plume_msgs::msg::LcdpEvent& e, const SampleLimits& limits);

// The declarator must be one the scenario gives that vehicle.
Reason check_source_declaration(const plume_msgs::msg::SourceDeclaration& d, const SampleLimits& limits);

// The world's reading for one vehicle: known id, a period the run can have,
// no samples for period 0 and at most one per world step otherwise, finite
// values, a non-negative concentration, neighbours finite and in the area.
Reason check_sensor_reading(const plume_msgs::msg::SensorReading& r, const SampleLimits& limits);

// This run, a phase the wire contract defines, a time inside the run, lost
// ids the scenario knows, no more live vehicles than the scenario has.
Reason check_run_status(const plume_msgs::msg::RunStatus& s, const SampleLimits& limits);

// Equal-length filament sequences, grid_nx * grid_ny flow values, finite numbers.
Reason check_plume_snapshot(const plume_msgs::msg::PlumeSnapshot& p, const SampleLimits& limits);

}  // namespace plume::world
