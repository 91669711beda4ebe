#include "scenarios/bus_run/run_result_json.h"
#include "scenarios/json_whole.h"

namespace plume::scenarios {

namespace {

// A trace is long: one compact row per world step, [t, x, y, heading, mode, detected, concentration].
nlohmann::json trace_rows(const std::vector<TracePoint>& trace) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& p : trace)
    rows.push_back({p.t_s, p.p_m.x(), p.p_m.y(), p.heading_rad, p.mode, p.detected, p.concentration});
  return rows;
}

std::vector<TracePoint> trace_points(const nlohmann::json& rows) {
  std::vector<TracePoint> trace;
  trace.reserve(rows.size());
  for (const auto& r : rows) {
    trace.push_back({r.at(0).get<double>(), Eigen::Vector2d(r.at(1).get<double>(), r.at(2).get<double>()),
                     r.at(3).get<double>(), whole_number<std::uint8_t>(r.at(4), "trace mode"), r.at(5).get<bool>(), r.at(6).get<double>()});
  }
  return trace;
}

}  // namespace

void to_json(nlohmann::json& j, const RunResult& r) {
  j = nlohmann::json::object();
  j["run_index"] = r.run_index;
  j["run_seed"] = r.run_seed;
  j["end_t_s"] = r.end_t_s;
  auto& vehicles = j["vehicles"] = nlohmann::json::array();
  for (const auto& v : r.vehicles) {
    nlohmann::json jv;
    jv["id"] = v.id;
    jv["declarators"] = v.declarators;
    jv["declarations"] = v.declarations;
    jv["lcdps"] = v.lcdps;
    jv["first_near_source_t_s"] =
        v.first_near_source_t_s ? nlohmann::json(*v.first_near_source_t_s) : nlohmann::json(nullptr);
    jv["mission_complete"] = v.mission_complete;
    jv["lost"] = v.lost;
    if (v.rejected_reason) jv["rejected_reason"] = *v.rejected_reason;
    jv["end_t_s"] = v.end_t_s;
    jv["search_over_t_s"] = v.search_over_t_s ? nlohmann::json(*v.search_over_t_s) : nlohmann::json(nullptr);
    jv["closest_neighbour_m"] =
        v.closest_neighbour_m ? nlohmann::json(*v.closest_neighbour_m) : nlohmann::json(nullptr);
    jv["trace"] = trace_rows(v.trace);
    vehicles.push_back(std::move(jv));
  }
}

void from_json(const nlohmann::json& j, RunResult& r) {
  r.run_index = whole_number_at<std::uint32_t>(j, "run_index");
  r.run_seed = whole_number_at<std::uint64_t>(j, "run_seed");
  r.end_t_s = j.at("end_t_s").get<double>();
  r.vehicles.clear();
  for (const auto& jv : j.at("vehicles")) {
    VehicleRunResult v;
    v.id = jv.at("id").get<std::string>();
    v.declarators = jv.at("declarators").get<std::vector<std::string>>();
    jv.at("declarations").get_to(v.declarations);
    jv.at("lcdps").get_to(v.lcdps);
    const auto& near = jv.at("first_near_source_t_s");
    if (!near.is_null()) v.first_near_source_t_s = near.get<double>();
    v.mission_complete = jv.at("mission_complete").get<bool>();
    v.lost = jv.at("lost").get<bool>();
    if (jv.contains("rejected_reason")) v.rejected_reason = jv.at("rejected_reason").get<std::string>();
    v.end_t_s = jv.at("end_t_s").get<double>();
    const auto& over = jv.at("search_over_t_s");
    if (!over.is_null()) v.search_over_t_s = over.get<double>();
    const auto& closest = jv.at("closest_neighbour_m");
    if (!closest.is_null()) v.closest_neighbour_m = closest.get<double>();
    v.trace = trace_points(jv.at("trace"));
    r.vehicles.push_back(std::move(v));
  }
}

}  // namespace plume::scenarios
