#include "vehicles/agent_params.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "vehicles/angles.h"

namespace plume::vehicles {
namespace {

// One bounded parameter: its dotted name, value and interval. An open end
// excludes the bound itself (JSON Schema's exclusiveMinimum / exclusiveMaximum).
struct Bounded {
  const char* name;
  double value;
  double lo;
  double hi;
  bool lo_open = false;
  bool hi_open = false;
};

std::string interval(const Bounded& b) {
  auto num = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    return s;
  };
  return std::string(b.lo_open ? "(" : "[") + num(b.lo) + ", " + num(b.hi) + (b.hi_open ? ")" : "]");
}

void require(const Bounded& b) {
  const double v = b.value;
  const bool ok = std::isfinite(v) && (b.lo_open ? v > b.lo : v >= b.lo) && (b.hi_open ? v < b.hi : v <= b.hi);
  if (!ok) {
    throw std::invalid_argument(std::string("vehicle parameter ") + b.name + " must be in " + interval(b) +
                                ", found " + std::to_string(v));
  }
}

constexpr double kCoefficientLimit = 1e5;  // magnitude of any REMUS coefficient, SI units

}  // namespace

// The same bounds as scenarios/scenario.schema.json, which is their authority
// (tests/scenarios/schema_bounds_test.cpp holds the two equal).
void validate(const AgentParams& p) {
  const RemusParams& d = p.dynamics;
  const double c = kCoefficientLimit;
  const Bounded bounds[] = {
      {"dynamics.mass_kg", d.mass_kg, 0.0, c, true},
      {"dynamics.izz_kgm2", d.izz_kgm2, 0.0, c, true},
      {"dynamics.x_udot_kg", d.x_udot_kg, -c, c},
      {"dynamics.x_uu_kgpm", d.x_uu_kgpm, -c, 0.0, false, true},
      {"dynamics.y_vdot_kg", d.y_vdot_kg, -c, c},
      {"dynamics.y_rdot_kgm", d.y_rdot_kgm, -c, c},
      {"dynamics.n_vdot_kgm", d.n_vdot_kgm, -c, c},
      {"dynamics.n_rdot_kgm2", d.n_rdot_kgm2, -c, c},
      {"dynamics.y_vv_kgpm", d.y_vv_kgpm, -c, c},
      {"dynamics.y_rr_kgm", d.y_rr_kgm, -c, c},
      {"dynamics.n_vv_kg", d.n_vv_kg, -c, c},
      {"dynamics.n_rr_kgm2", d.n_rr_kgm2, -c, c},
      {"dynamics.y_uv_kgpm", d.y_uv_kgpm, -c, c},
      {"dynamics.y_ur_kg", d.y_ur_kg, -c, c},
      {"dynamics.n_uv_kg", d.n_uv_kg, -c, c},
      {"dynamics.n_ur_kgm", d.n_ur_kgm, -c, c},
      {"dynamics.y_uudr_kgpm", d.y_uudr_kgpm, -c, c},
      {"dynamics.n_uudr_kg", d.n_uudr_kg, -c, c},
      {"dynamics.x_vr_kg", d.x_vr_kg, -c, c},
      {"dynamics.x_rr_kgm", d.x_rr_kgm, -c, c},
      {"dynamics.rudder_max_rad", d.rudder_max_rad, 0.0, 0.5, true},
      {"dynamics.thrust_max_n", d.thrust_max_n, 0.0, 1000.0, true},
      {"dynamics.speed_min_mps", d.speed_min_mps, 0.0, 2.8},
      {"dynamics.speed_max_mps", d.speed_max_mps, 0.0, 10.0, true},
      {"autopilot.speed_gain_per_s", p.autopilot.speed_gain_per_s, 0.0, 20.0, true},
      {"autopilot.heading_gain", p.autopilot.heading_gain, 0.0, 20.0, true},
      {"autopilot.yaw_rate_gain_s", p.autopilot.yaw_rate_gain_s, 0.0, 20.0},
      {"autopilot.gain_reference_speed_mps", p.autopilot.gain_reference_speed_mps, 0.25, 2.8},
      // ... and at most dynamics.speed_max_mps (below).
      {"autopilot.speed_command_max_mps", p.autopilot.speed_command_max_mps, 0.25, 2.8},
      {"find_plume.speed_mps", p.find_plume.speed_mps, 0.25, 2.0},
      {"find_plume.leg_angle_from_upflow_rad", p.find_plume.leg_angle_from_upflow_rad, 0.0, kPi / 2},
      {"find_plume.boundary_margin_m", p.find_plume.boundary_margin_m, 0.0, 50.0},
      {"find_plume.lookahead_m", p.find_plume.lookahead_m, 0.0, 100.0},
      {"maintain_plume.speed_mps", p.maintain_plume.speed_mps, 0.25, 2.0},
      {"maintain_plume.track_in_offset_rad", p.maintain_plume.track_in_offset_rad, 0.0, kPi / 2},
      {"maintain_plume.track_out_offset_rad", p.maintain_plume.track_out_offset_rad, 0.0, kPi},
      {"maintain_plume.track_in_hold_s", p.maintain_plume.track_in_hold_s, 0.0, 10.0},
      {"maintain_plume.track_out_duration_s", p.maintain_plume.track_out_duration_s, 0.0, 60.0},
      {"reacquire_plume.speed_mps", p.reacquire_plume.speed_mps, 0.25, 2.0},
      {"reacquire_plume.leaf_length_m", p.reacquire_plume.leaf_length_m, 2.0, 100.0},
      {"reacquire_plume.leaf_half_width_rad", p.reacquire_plume.leaf_half_width_rad, 0.0, kPi / 4},
      {"reacquire_plume.leaf_axis_from_upflow_rad", p.reacquire_plume.leaf_axis_from_upflow_rad, 0.0, kPi / 2},
      {"reacquire_plume.down_leaf_length_m", p.reacquire_plume.down_leaf_length_m, 2.0, 100.0},
      {"reacquire_plume.down_leaf_half_width_rad", p.reacquire_plume.down_leaf_half_width_rad, 0.0, kPi / 4},
      {"reacquire_plume.capture_radius_m", p.reacquire_plume.capture_radius_m, 0.1, 20.0},
      {"reacquire_plume.repetitions", double(p.reacquire_plume.repetitions), 1.0, 20.0},
      {"return_home.speed_mps", p.return_home.speed_mps, 0.25, 2.0},
      {"return_home.arrival_radius_m", p.return_home.arrival_radius_m, 0.5, 50.0},
      {"avoidance.min_separation_m", p.avoidance.min_separation_m, 0.5, 50.0},
      {"avoidance.pass_distance_m", p.avoidance.pass_distance_m, 0.5, 100.0},
      {"avoidance.engage_distance_m", p.avoidance.engage_distance_m, 1.0, 200.0},
      {"avoidance.speed_mps", p.avoidance.speed_mps, 0.25, 2.0},
      {"avoidance.horizon_s", p.avoidance.horizon_s, 0.0, 60.0},
      {"avoidance.stand_on_distance_m", p.avoidance.stand_on_distance_m, 0.5, 50.0},
      {"cooperation.turn_zone_m", p.cooperation.turn_zone_m, 1.0, 100.0},
      {"cooperation.turn_station_m", p.cooperation.turn_station_m, 1.0, 100.0},
      {"cooperation.turn_claim_age_s", p.cooperation.turn_claim_age_s, 1.0, 1000.0},
      {"cooperation.turn_wait_max_s", p.cooperation.turn_wait_max_s, 0.0, 10000.0},
      {"siz_t.lcdp_count", double(p.siz_t.lcdp_count), 2.0, 100.0},
      {"siz_t.epsilon_m", p.siz_t.epsilon_m, 0.0, 100.0, true},
      {"siz_f.epsilon_m", p.siz_f.epsilon_m, 0.0, 100.0, true},
      {"siz_f.n_min", double(p.siz_f.n_min), 0.0, 1000.0},
      {"flow_filter_time_constant_s", p.flow_filter_time_constant_s, 0.0, 10.0},
  };
  for (const Bounded& b : bounds) require(b);
  if (p.autopilot.speed_command_max_mps > d.speed_max_mps) {
    throw std::invalid_argument("vehicle parameter autopilot.speed_command_max_mps must be at most "
                                "dynamics.speed_max_mps (" +
                                std::to_string(d.speed_max_mps) + "), found " +
                                std::to_string(p.autopilot.speed_command_max_mps));
  }
}

}  // namespace plume::vehicles
