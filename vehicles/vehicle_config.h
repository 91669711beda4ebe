#pragma once
// JSON edge of the vehicles folder: to_json/from_json for AgentParams, every
// sub-struct and MissionContext. Keys are the member names, listed once per
// struct below; Eigen 2-vectors are [x, y] (components/json/vector2_json.h).
// from_json requires every key (the scenario loader fills defaults from the
// JSON Schema first, so a missing key here means the schema and the struct
// disagree) and throws nlohmann::json exceptions (out_of_range for a missing
// key, type_error for a wrong type).
#include <nlohmann/json.hpp>

#include "components/json/vector2_json.h"
#include "vehicles/agent_params.h"

namespace plume::vehicles {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RemusParams, mass_kg, izz_kgm2, x_udot_kg, x_uu_kgpm, y_vdot_kg, y_rdot_kgm,
                                   n_vdot_kgm, n_rdot_kgm2, y_vv_kgpm, y_rr_kgm, n_vv_kg, n_rr_kgm2, y_uv_kgpm,
                                   y_ur_kg, n_uv_kg, n_ur_kgm, y_uudr_kgpm, n_uudr_kg, x_vr_kg, x_rr_kgm,
                                   rudder_max_rad, thrust_max_n, speed_min_mps, speed_max_mps)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(AutopilotParams, speed_gain_per_s, heading_gain, yaw_rate_gain_s,
                                   gain_reference_speed_mps, speed_command_max_mps)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(FindPlumeParams, speed_mps, leg_angle_from_upflow_rad, boundary_margin_m,
                                   lookahead_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(MaintainPlumeParams, speed_mps, track_in_offset_rad, track_out_offset_rad,
                                   track_in_hold_s, track_out_duration_s)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ReacquirePlumeParams, speed_mps, leaf_length_m, leaf_half_width_rad,
                                   leaf_axis_from_upflow_rad, down_leaf_length_m, down_leaf_half_width_rad,
                                   alternate_sides, capture_radius_m, repetitions)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ReturnHomeParams, speed_mps, arrival_radius_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(AvoidanceParams, enabled, min_separation_m, pass_distance_m, engage_distance_m,
                                   speed_mps, horizon_s, yield_to_upflow, stand_on_distance_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SizTParams, enabled, lcdp_count, epsilon_m)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SizFParams, enabled, epsilon_m, n_min)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CooperationParams, declaration_ends_search, cloverleaf_away_from_neighbours,
                                   cloverleaf_turns, turns_after_cooperative_declaration, turn_zone_m,
                                   turn_station_m, turn_claim_age_s, turn_wait_max_s)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(AgentParams, dynamics, autopilot, find_plume, maintain_plume, reacquire_plume,
                                   return_home, avoidance, siz_t, siz_f, cooperation, advect_by_current,
                                   flow_filter_time_constant_s)

// {"home_m": [x, y], "t_start_s": ..., "t_max_s": ..., "area_m": {"min_m": [x, y], "max_m": [x, y]}}
void to_json(nlohmann::json& j, const MissionContext& m);
void from_json(const nlohmann::json& j, MissionContext& m);

}  // namespace plume::vehicles
