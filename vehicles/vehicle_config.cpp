#include "vehicles/vehicle_config.h"

namespace plume::vehicles {

namespace {

using nlohmann::json;

// One field list per struct serves both directions: fields(p, f) calls
// f("key", member) for every member, in declaration order.
template <class P, class F>
void fields(P& p, F&& f, RemusParams*) {
  f("mass_kg", p.mass_kg);
  f("izz_kgm2", p.izz_kgm2);
  f("x_udot_kg", p.x_udot_kg);
  f("x_uu_kgpm", p.x_uu_kgpm);
  f("y_vdot_kg", p.y_vdot_kg);
  f("y_rdot_kgm", p.y_rdot_kgm);
  f("n_vdot_kgm", p.n_vdot_kgm);
  f("n_rdot_kgm2", p.n_rdot_kgm2);
  f("y_vv_kgpm", p.y_vv_kgpm);
  f("y_rr_kgm", p.y_rr_kgm);
  f("n_vv_kg", p.n_vv_kg);
  f("n_rr_kgm2", p.n_rr_kgm2);
  f("y_uv_kgpm", p.y_uv_kgpm);
  f("y_ur_kg", p.y_ur_kg);
  f("n_uv_kg", p.n_uv_kg);
  f("n_ur_kgm", p.n_ur_kgm);
  f("y_uudr_kgpm", p.y_uudr_kgpm);
  f("n_uudr_kg", p.n_uudr_kg);
  f("x_vr_kg", p.x_vr_kg);
  f("x_rr_kgm", p.x_rr_kgm);
  f("rudder_max_rad", p.rudder_max_rad);
  f("thrust_max_n", p.thrust_max_n);
  f("speed_min_mps", p.speed_min_mps);
  f("speed_max_mps", p.speed_max_mps);
}

template <class P, class F>
void fields(P& p, F&& f, AutopilotParams*) {
  f("speed_gain_per_s", p.speed_gain_per_s);
  f("heading_gain", p.heading_gain);
  f("yaw_rate_gain_s", p.yaw_rate_gain_s);
  f("gain_reference_speed_mps", p.gain_reference_speed_mps);
  f("speed_command_max_mps", p.speed_command_max_mps);
}

template <class P, class F>
void fields(P& p, F&& f, FindPlumeParams*) {
  f("speed_mps", p.speed_mps);
  f("leg_angle_from_upflow_rad", p.leg_angle_from_upflow_rad);
  f("boundary_margin_m", p.boundary_margin_m);
  f("lookahead_m", p.lookahead_m);
}

template <class P, class F>
void fields(P& p, F&& f, MaintainPlumeParams*) {
  f("speed_mps", p.speed_mps);
  f("track_in_offset_rad", p.track_in_offset_rad);
  f("track_out_offset_rad", p.track_out_offset_rad);
  f("track_in_hold_s", p.track_in_hold_s);
  f("track_out_duration_s", p.track_out_duration_s);
}

template <class P, class F>
void fields(P& p, F&& f, ReacquirePlumeParams*) {
  f("speed_mps", p.speed_mps);
  f("leaf_length_m", p.leaf_length_m);
  f("leaf_half_width_rad", p.leaf_half_width_rad);
  f("leaf_axis_from_upflow_rad", p.leaf_axis_from_upflow_rad);
  f("down_leaf_length_m", p.down_leaf_length_m);
  f("down_leaf_half_width_rad", p.down_leaf_half_width_rad);
  f("alternate_sides", p.alternate_sides);
  f("capture_radius_m", p.capture_radius_m);
  f("repetitions", p.repetitions);
}

template <class P, class F>
void fields(P& p, F&& f, ReturnHomeParams*) {
  f("speed_mps", p.speed_mps);
  f("arrival_radius_m", p.arrival_radius_m);
}

template <class P, class F>
void fields(P& p, F&& f, AvoidanceParams*) {
  f("enabled", p.enabled);
  f("min_separation_m", p.min_separation_m);
  f("pass_distance_m", p.pass_distance_m);
  f("engage_distance_m", p.engage_distance_m);
  f("speed_mps", p.speed_mps);
}

template <class P, class F>
void fields(P& p, F&& f, SizTParams*) {
  f("enabled", p.enabled);
  f("lcdp_count", p.lcdp_count);
  f("epsilon_m", p.epsilon_m);
}

template <class P, class F>
void fields(P& p, F&& f, SizFParams*) {
  f("enabled", p.enabled);
  f("epsilon_m", p.epsilon_m);
  f("n_min", p.n_min);
}

template <class P, class F>
void fields(P& p, F&& f, AgentParams*) {
  f("dynamics", p.dynamics);
  f("autopilot", p.autopilot);
  f("find_plume", p.find_plume);
  f("maintain_plume", p.maintain_plume);
  f("reacquire_plume", p.reacquire_plume);
  f("return_home", p.return_home);
  f("avoidance", p.avoidance);
  f("siz_t", p.siz_t);
  f("siz_f", p.siz_f);
  f("advect_by_current", p.advect_by_current);
  f("flow_filter_time_constant_s", p.flow_filter_time_constant_s);
}

template <class T>
void write(json& j, const T& p) {
  j = json::object();
  fields(p, [&j](const char* key, const auto& member) { j[key] = member; },
         static_cast<T*>(nullptr));
}

template <class T>
void read(const json& j, T& p) {
  // at() throws out_of_range on a missing key; get_to() throws type_error on a wrong type.
  fields(p, [&j](const char* key, auto& member) { j.at(key).get_to(member); },
         static_cast<T*>(nullptr));
}

}  // namespace

void to_json(json& j, const RemusParams& p) { write(j, p); }
void from_json(const json& j, RemusParams& p) { read(j, p); }
void to_json(json& j, const AutopilotParams& p) { write(j, p); }
void from_json(const json& j, AutopilotParams& p) { read(j, p); }
void to_json(json& j, const FindPlumeParams& p) { write(j, p); }
void from_json(const json& j, FindPlumeParams& p) { read(j, p); }
void to_json(json& j, const MaintainPlumeParams& p) { write(j, p); }
void from_json(const json& j, MaintainPlumeParams& p) { read(j, p); }
void to_json(json& j, const ReacquirePlumeParams& p) { write(j, p); }
void from_json(const json& j, ReacquirePlumeParams& p) { read(j, p); }
void to_json(json& j, const ReturnHomeParams& p) { write(j, p); }
void from_json(const json& j, ReturnHomeParams& p) { read(j, p); }
void to_json(json& j, const AvoidanceParams& p) { write(j, p); }
void from_json(const json& j, AvoidanceParams& p) { read(j, p); }
void to_json(json& j, const SizTParams& p) { write(j, p); }
void from_json(const json& j, SizTParams& p) { read(j, p); }
void to_json(json& j, const SizFParams& p) { write(j, p); }
void from_json(const json& j, SizFParams& p) { read(j, p); }
void to_json(json& j, const AgentParams& p) { write(j, p); }
void from_json(const json& j, AgentParams& p) { read(j, p); }

json vector2_to_json(const Eigen::Vector2d& v) { return json::array({v.x(), v.y()}); }

Eigen::Vector2d vector2_from_json(const json& j) {
  if (!j.is_array() || j.size() != 2) {
    throw json::type_error::create(302, "expected an array [x, y] of two numbers", &j);
  }
  return Eigen::Vector2d(j.at(0).get<double>(), j.at(1).get<double>());
}

void to_json(json& j, const MissionContext& m) {
  j = json{{"home_m", vector2_to_json(m.home_m)},
           {"t_start_s", m.t_start_s},
           {"t_max_s", m.t_max_s},
           {"area_m", {{"min_m", vector2_to_json(m.area_m.min())},
                       {"max_m", vector2_to_json(m.area_m.max())}}}};
}

void from_json(const json& j, MissionContext& m) {
  m.home_m = vector2_from_json(j.at("home_m"));
  j.at("t_start_s").get_to(m.t_start_s);
  j.at("t_max_s").get_to(m.t_max_s);
  const json& area = j.at("area_m");
  m.area_m = Eigen::AlignedBox2d(vector2_from_json(area.at("min_m")),
                                 vector2_from_json(area.at("max_m")));
}

}  // namespace plume::vehicles
