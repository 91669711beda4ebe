#include "vehicles/vehicle_config.h"

namespace plume::vehicles {

using nlohmann::json;

void to_json(json& j, const MissionContext& m) {
  j = json{{"home_m", m.home_m},
           {"t_start_s", m.t_start_s},
           {"t_max_s", m.t_max_s},
           {"vehicle_key", m.vehicle_key},
           {"area_m", {{"min_m", m.area_m.min()}, {"max_m", m.area_m.max()}}}};
}

void from_json(const json& j, MissionContext& m) {
  j.at("home_m").get_to(m.home_m);
  j.at("t_start_s").get_to(m.t_start_s);
  j.at("t_max_s").get_to(m.t_max_s);
  j.at("vehicle_key").get_to(m.vehicle_key);
  const json& area = j.at("area_m");
  m.area_m = Eigen::AlignedBox2d(area.at("min_m").get<Eigen::Vector2d>(), area.at("max_m").get<Eigen::Vector2d>());
}

}  // namespace plume::vehicles
