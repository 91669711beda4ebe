#include "world/service/sample_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace plume::world {

namespace msg = plume_msgs::msg;

namespace {

constexpr std::uint8_t kLastPhase = 4;       // RunStatus.idl: 4 = aborted
constexpr std::uint8_t kLastMode = 4;        // VehicleState.idl: 4 = done
constexpr std::uint32_t kMaxStepsPerPeriod = 1000;  // the bound of VehicleState.poses
constexpr std::uint32_t kMaxNeighbours = 32;        // the bound of SensorReading.neighbours
constexpr std::uint32_t kMaxLcdpsUsed = 1000000;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string field(const char* type, const std::string& name) { return std::string(type) + "." + name; }

std::string indexed(const char* sequence, std::size_t i, const char* member) {
  return std::string(sequence) + "[" + std::to_string(i) + "]." + member;
}

Reason not_finite(const std::string& where, double v) {
  return where + " = " + number(v) + ": expected a finite number";
}

Reason finite(const char* type, const std::string& name, double v) {
  if (std::isfinite(v)) return std::nullopt;
  return not_finite(field(type, name), v);
}

Reason in_area(const char* type, const std::string& x_name, double x_m, const std::string& y_name, double y_m,
               const SampleLimits& l) {
  if (!std::isfinite(x_m)) return not_finite(field(type, x_name), x_m);
  if (!std::isfinite(y_m)) return not_finite(field(type, y_name), y_m);
  if (x_m < l.x_min_m - l.margin_m || x_m > l.x_max_m + l.margin_m) {
    return field(type, x_name) + " = " + number(x_m) + " m: outside the area [" + number(l.x_min_m) + ", " +
           number(l.x_max_m) + "] m plus a " + number(l.margin_m) + " m margin";
  }
  if (y_m < l.y_min_m - l.margin_m || y_m > l.y_max_m + l.margin_m) {
    return field(type, y_name) + " = " + number(y_m) + " m: outside the area [" + number(l.y_min_m) + ", " +
           number(l.y_max_m) + "] m plus a " + number(l.margin_m) + " m margin";
  }
  return std::nullopt;
}

Reason in_run(const char* type, const std::string& name, double t_s, const SampleLimits& l) {
  if (!std::isfinite(t_s)) return not_finite(field(type, name), t_s);
  if (t_s < l.t_start_s - 0.5 * l.dt_s || t_s > l.t_end_s) {
    return field(type, name) + " = " + number(t_s) + " s: outside the run [" + number(l.t_start_s) + ", " +
           number(l.t_end_s) + "] s";
  }
  return std::nullopt;
}

const KnownVehicle* find_vehicle(const SampleLimits& l, const std::string& id) {
  for (const auto& v : l.vehicles)
    if (v.id == id) return &v;
  return nullptr;
}

Reason known_vehicle(const char* type, const std::string& id, const SampleLimits& l) {
  if (find_vehicle(l, id)) return std::nullopt;
  return field(type, "vehicle_id") + " = '" + id + "': not a vehicle of this run";
}

Reason period_in_run(const char* type, std::uint32_t period, const SampleLimits& l) {
  if (period <= l.max_period) return std::nullopt;
  return field(type, "period") + " = " + std::to_string(period) + ": the run has periods 0.." +
         std::to_string(l.max_period);
}

double period_start_s(std::uint32_t period, const SampleLimits& l) {
  return l.t_start_s + static_cast<double>(period) * l.steps_per_period * l.dt_s;
}

// Half a world step: any drift a sum of steps can carry is far below it, and
// a time off by more is another step.
bool same_step(double a_s, double b_s, const SampleLimits& l) { return std::fabs(a_s - b_s) <= 0.5 * l.dt_s; }

#define PLUME_CHECK(expr)        \
  do {                           \
    if (Reason r_ = (expr)) return r_; \
  } while (false)

}  // namespace

SampleLimits sample_limits(const msg::RunInfo& info, std::vector<KnownVehicle> vehicles) {
  SampleLimits l;
  l.run_id = info.run_id().to_string();
  l.x_min_m = info.area_x_min_m();
  l.x_max_m = info.area_x_max_m();
  l.y_min_m = info.area_y_min_m();
  l.y_max_m = info.area_y_max_m();
  l.margin_m = std::max(l.x_max_m - l.x_min_m, l.y_max_m - l.y_min_m);
  l.dt_s = info.dt_s();
  l.steps_per_period = info.steps_per_period();
  l.t_start_s = info.t_start_s();
  const double period_s = l.steps_per_period * l.dt_s;
  l.max_period = period_s > 0 ? static_cast<std::uint32_t>(std::ceil(info.t_max_s() / period_s)) + 2 : 0;
  l.t_end_s = period_start_s(l.max_period + 1, l);
  l.vehicles = std::move(vehicles);
  return l;
}

Reason check_run_info(const msg::RunInfo& info, const std::string& expected_run_id) {
  constexpr const char* T = "RunInfo";
  if (info.run_id().to_string() != expected_run_id) {
    return field(T, "run_id") + " = '" + info.run_id().to_string() + "': expected '" + expected_run_id + "'";
  }
  PLUME_CHECK(finite(T, "dt_s", info.dt_s()));
  PLUME_CHECK(finite(T, "t_start_s", info.t_start_s()));
  PLUME_CHECK(finite(T, "t_max_s", info.t_max_s()));
  PLUME_CHECK(finite(T, "area_x_min_m", info.area_x_min_m()));
  PLUME_CHECK(finite(T, "area_x_max_m", info.area_x_max_m()));
  PLUME_CHECK(finite(T, "area_y_min_m", info.area_y_min_m()));
  PLUME_CHECK(finite(T, "area_y_max_m", info.area_y_max_m()));
  if (!(info.dt_s() > 0.0)) return field(T, "dt_s") + " = " + number(info.dt_s()) + ": expected > 0";
  if (!(info.t_start_s() >= 0.0)) return field(T, "t_start_s") + " = " + number(info.t_start_s()) + ": expected >= 0";
  if (!(info.t_max_s() > 0.0)) return field(T, "t_max_s") + " = " + number(info.t_max_s()) + ": expected > 0";
  if (info.steps_per_period() < 1 || info.steps_per_period() > kMaxStepsPerPeriod) {
    return field(T, "steps_per_period") + " = " + std::to_string(info.steps_per_period()) + ": expected 1.." +
           std::to_string(kMaxStepsPerPeriod);
  }
  if (!(info.area_x_min_m() < info.area_x_max_m()) || !(info.area_y_min_m() < info.area_y_max_m())) {
    return std::string(T) + " area [" + number(info.area_x_min_m()) + ", " + number(info.area_x_max_m()) + "] x [" +
           number(info.area_y_min_m()) + ", " + number(info.area_y_max_m()) + "] m: expected min < max";
  }
  return std::nullopt;
}

Reason check_vehicle_announce(const msg::VehicleAnnounce& a, const SampleLimits& l) {
  constexpr const char* T = "VehicleAnnounce";
  if (a.run_id().to_string() != l.run_id) {
    return field(T, "run_id") + " = '" + a.run_id().to_string() + "': expected '" + l.run_id + "'";
  }
  if (a.kind() == msg::VehicleAnnounce_Constants::KIND_OBSERVER) return std::nullopt;
  PLUME_CHECK(known_vehicle(T, a.vehicle_id().to_string(), l));
  return in_area(T, "home_x_m", a.home_x_m(), "home_y_m", a.home_y_m(), l);
}

Reason check_vehicle_state(const msg::VehicleState& s, const SampleLimits& l) {
  constexpr const char* T = "VehicleState";
  PLUME_CHECK(known_vehicle(T, s.vehicle_id().to_string(), l));
  PLUME_CHECK(period_in_run(T, s.period(), l));
  PLUME_CHECK(finite(T, "t_s", s.t_s()));
  const double start_s = period_start_s(s.period(), l);
  if (!same_step(s.t_s(), start_s, l)) {
    return field(T, "t_s") + " = " + number(s.t_s()) + " s: period " + std::to_string(s.period()) + " starts at " +
           number(start_s) + " s";
  }
  PLUME_CHECK(finite(T, "speed_mps", s.speed_mps()));
  if (std::fabs(s.speed_mps()) > l.max_speed_mps) {
    return field(T, "speed_mps") + " = " + number(s.speed_mps()) + " m/s: expected at most " +
           number(l.max_speed_mps) + " m/s";
  }
  if (s.mode() > kLastMode) {
    return field(T, "mode") + " = " + std::to_string(s.mode()) + ": expected 0.." + std::to_string(kLastMode);
  }
  const auto& poses = s.poses();
  const std::size_t expected = s.mission_complete() ? 0 : l.steps_per_period;
  if (poses.size() != expected) {
    return field(T, "poses") + " has " + std::to_string(poses.size()) + " poses: expected " +
           std::to_string(expected) + (s.mission_complete() ? " once mission_complete" : ", one per world step");
  }
  for (std::size_t j = 0; j < poses.size(); ++j) {
    const auto& p = poses[j];
    if (!std::isfinite(p.t_s())) return not_finite(field(T, indexed("poses", j, "t_s")), p.t_s());
    const double step_s = s.t_s() + static_cast<double>(j) * l.dt_s;
    if (!same_step(p.t_s(), step_s, l)) {
      return field(T, indexed("poses", j, "t_s")) + " = " + number(p.t_s()) + " s: expected " + number(step_s) +
             " s (world step " + std::to_string(j) + " of the period)";
    }
    PLUME_CHECK(in_area(T, indexed("poses", j, "x_m"), p.x_m(), indexed("poses", j, "y_m"), p.y_m(), l));
    if (!std::isfinite(p.heading_rad())) {
      return not_finite(field(T, indexed("poses", j, "heading_rad")), p.heading_rad());
    }
  }
  return std::nullopt;
}

Reason check_answer_period(const msg::VehicleState& s, std::uint32_t asked_period) {
  if (s.period() == asked_period) return std::nullopt;
  return "VehicleState.period = " + std::to_string(s.period()) + ": expected " + std::to_string(asked_period) +
         " (the period asked)";
}

Reason check_lcdp_event(const msg::LcdpEvent& e, const SampleLimits& l) {
  constexpr const char* T = "LcdpEvent";
  PLUME_CHECK(known_vehicle(T, e.vehicle_id().to_string(), l));
  PLUME_CHECK(in_run(T, "t_s", e.t_s(), l));
  PLUME_CHECK(in_area(T, "x_m", e.x_m(), "y_m", e.y_m(), l));
  return finite(T, "flow_direction_rad", e.flow_direction_rad());
}

Reason check_source_declaration(const msg::SourceDeclaration& d, const SampleLimits& l) {
  constexpr const char* T = "SourceDeclaration";
  const std::string id = d.vehicle_id().to_string();
  const KnownVehicle* v = find_vehicle(l, id);
  if (!v) return field(T, "vehicle_id") + " = '" + id + "': not a vehicle of this run";
  const std::string name = d.declarator().to_string();
  if (std::find(v->declarators.begin(), v->declarators.end(), name) == v->declarators.end()) {
    std::string known;
    for (const auto& k : v->declarators) known += (known.empty() ? "" : ", ") + k;
    return field(T, "declarator") + " = '" + name + "': vehicle " + id + " runs " +
           (known.empty() ? std::string("no declarator") : known);
  }
  PLUME_CHECK(in_run(T, "t_s", d.t_s(), l));
  PLUME_CHECK(in_area(T, "x_m", d.x_m(), "y_m", d.y_m(), l));
  if (d.lcdps_used() > kMaxLcdpsUsed) {
    return field(T, "lcdps_used") + " = " + std::to_string(d.lcdps_used()) + ": expected at most " +
           std::to_string(kMaxLcdpsUsed);
  }
  return std::nullopt;
}

Reason check_sensor_reading(const msg::SensorReading& r, const SampleLimits& l) {
  constexpr const char* T = "SensorReading";
  PLUME_CHECK(known_vehicle(T, r.vehicle_id().to_string(), l));
  PLUME_CHECK(period_in_run(T, r.period(), l));
  PLUME_CHECK(in_run(T, "t_s", r.t_s(), l));
  const auto& samples = r.samples();
  const std::size_t most = r.period() == 0 ? 0 : l.steps_per_period;
  if (samples.size() > most) {
    return field(T, "samples") + " has " + std::to_string(samples.size()) + " samples: expected at most " +
           std::to_string(most) + (r.period() == 0 ? " in period 0" : ", one per world step");
  }
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const auto& s = samples[j];
    if (!std::isfinite(s.t_s())) return not_finite(field(T, indexed("samples", j, "t_s")), s.t_s());
    if (!std::isfinite(s.concentration())) {
      return not_finite(field(T, indexed("samples", j, "concentration")), s.concentration());
    }
    if (s.concentration() < 0.0) {
      return field(T, indexed("samples", j, "concentration")) + " = " + number(s.concentration()) +
             ": expected >= 0";
    }
    PLUME_CHECK(finite(T, indexed("samples", j, "flow_u_mps"), s.flow_u_mps()));
    PLUME_CHECK(finite(T, indexed("samples", j, "flow_v_mps"), s.flow_v_mps()));
  }
  if (r.neighbours().size() > kMaxNeighbours) {
    return field(T, "neighbours") + " has " + std::to_string(r.neighbours().size()) + ": expected at most " +
           std::to_string(kMaxNeighbours);
  }
  for (std::size_t j = 0; j < r.neighbours().size(); ++j) {
    const auto& n = r.neighbours()[j];
    PLUME_CHECK(in_area(T, indexed("neighbours", j, "x_m"), n.x_m(), indexed("neighbours", j, "y_m"), n.y_m(), l));
  }
  // What the world relays from the other vehicles: each a valid event of its
  // own (the checks the world made when it arrived), never the reader's own.
  const std::string own = r.vehicle_id().to_string();
  for (std::size_t j = 0; j < r.swarm_lcdps().size(); ++j) {
    const auto& e = r.swarm_lcdps()[j];
    const std::string where = field(T, "swarm_lcdps[" + std::to_string(j) + "]");
    if (e.vehicle_id() == own) return where + ".vehicle_id = '" + own + "': the reading's own vehicle";
    if (Reason why = check_lcdp_event(e, l)) return where + ": " + *why;
  }
  for (std::size_t j = 0; j < r.swarm_declarations().size(); ++j) {
    const auto& d = r.swarm_declarations()[j];
    const std::string where = field(T, "swarm_declarations[" + std::to_string(j) + "]");
    if (d.vehicle_id() == own) return where + ".vehicle_id = '" + own + "': the reading's own vehicle";
    if (Reason why = check_source_declaration(d, l)) return where + ": " + *why;
  }
  return std::nullopt;
}

Reason check_run_status(const msg::RunStatus& s, const SampleLimits& l) {
  constexpr const char* T = "RunStatus";
  if (s.run_id().to_string() != l.run_id) {
    return field(T, "run_id") + " = '" + s.run_id().to_string() + "': expected '" + l.run_id + "'";
  }
  if (s.phase() > kLastPhase) {
    return field(T, "phase") + " = " + std::to_string(s.phase()) + ": expected 0.." + std::to_string(kLastPhase);
  }
  PLUME_CHECK(period_in_run(T, s.period(), l));
  PLUME_CHECK(finite(T, "t_s", s.t_s()));
  if (s.t_s() < 0.0 || s.t_s() > l.t_end_s) {
    return field(T, "t_s") + " = " + number(s.t_s()) + " s: outside the run [0, " + number(l.t_end_s) + "] s";
  }
  if (s.live_vehicles() > l.vehicles.size()) {
    return field(T, "live_vehicles") + " = " + std::to_string(s.live_vehicles()) + ": the run has " +
           std::to_string(l.vehicles.size()) + " vehicles";
  }
  for (std::size_t j = 0; j < s.lost_vehicle_ids().size(); ++j) {
    const std::string id = s.lost_vehicle_ids()[j].to_string();
    if (!find_vehicle(l, id)) {
      return field(T, "lost_vehicle_ids[" + std::to_string(j) + "]") + " = '" + id + "': not a vehicle of this run";
    }
  }
  return std::nullopt;
}

Reason check_plume_snapshot(const msg::PlumeSnapshot& p, const SampleLimits& l) {
  constexpr const char* T = "PlumeSnapshot";
  if (p.run_id().to_string() != l.run_id) {
    return field(T, "run_id") + " = '" + p.run_id().to_string() + "': expected '" + l.run_id + "'";
  }
  PLUME_CHECK(finite(T, "t_s", p.t_s()));
  const std::size_t n = p.filament_x_m().size();
  if (p.filament_y_m().size() != n || p.filament_r_m().size() != n) {
    return std::string(T) + " filament sequences have " + std::to_string(n) + " / " +
           std::to_string(p.filament_y_m().size()) + " / " + std::to_string(p.filament_r_m().size()) +
           " values: expected equal lengths";
  }
  const std::uint64_t nodes = static_cast<std::uint64_t>(p.grid_nx()) * p.grid_ny();
  if (p.flow_u_mps().size() != nodes || p.flow_v_mps().size() != nodes) {
    return std::string(T) + " flow sequences have " + std::to_string(p.flow_u_mps().size()) + " / " +
           std::to_string(p.flow_v_mps().size()) + " values: expected grid_nx * grid_ny = " + std::to_string(nodes);
  }
  const auto all_finite = [](const std::vector<float>& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
  };
  if (!all_finite(p.filament_x_m()) || !all_finite(p.filament_y_m()) || !all_finite(p.filament_r_m())) {
    return std::string(T) + " filament values: expected finite numbers";
  }
  if (!all_finite(p.flow_u_mps()) || !all_finite(p.flow_v_mps())) {
    return std::string(T) + " flow values: expected finite numbers";
  }
  PLUME_CHECK(finite(T, "grid_x0_m", p.grid_x0_m()));
  PLUME_CHECK(finite(T, "grid_y0_m", p.grid_y0_m()));
  PLUME_CHECK(finite(T, "grid_dx_m", p.grid_dx_m()));
  return finite(T, "grid_dy_m", p.grid_dy_m());
}

}  // namespace plume::world
