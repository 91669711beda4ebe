#pragma once
// What one run produced, before scoring: per vehicle, its declarations, LCDPs,
// the first time it came near the source and (optionally) its trajectory.
// Every implementation of run_single() (pure cores here, component buses in
// scenarios/bus_run/) fills the same struct, so their results can be compared
// field by field. All times are mission time: seconds since the vehicles left
// home, i.e. world time minus the spin-up.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace plume::scenarios {

struct DeclarationRecord {
  std::string declarator;  // e.g. "siz_t", "siz_f"
  double t_s = 0.0;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  std::uint32_t lcdps_used = 0;  // as reported by the declarator

  bool operator==(const DeclarationRecord& o) const {
    return declarator == o.declarator && t_s == o.t_s && p_m == o.p_m && lcdps_used == o.lcdps_used;
  }
};

struct LcdpRecord {
  double t_s = 0.0;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  double flow_direction_rad = 0.0;
  std::uint8_t contact_leaf = 0;  // vehicles::Lcdp::contact_leaf: 0 Find-Plume, 1..3 cloverleaf leaf

  bool operator==(const LcdpRecord& o) const {
    return t_s == o.t_s && p_m == o.p_m && flow_direction_rad == o.flow_direction_rad &&
           contact_leaf == o.contact_leaf;
  }
};

// One row of a --trace CSV: the vehicle's state at one world step.
struct TracePoint {
  double t_s = 0.0;
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  std::uint8_t mode = 0;  // vehicles::Mode as its underlying value
  bool detected = false;
  double concentration = 0.0;

  bool operator==(const TracePoint& o) const {
    return t_s == o.t_s && p_m == o.p_m && heading_rad == o.heading_rad && mode == o.mode &&
           detected == o.detected && concentration == o.concentration;
  }
};

struct VehicleRunResult {
  std::string id;
  std::vector<std::string> declarators;  // the declarators this vehicle runs, in order
  std::vector<DeclarationRecord> declarations;
  std::vector<LcdpRecord> lcdps;
  std::optional<double> first_near_source_t_s;  // first time within 10 m of the source
  bool mission_complete = false;                // returned home (or done) before the end
  bool lost = false;                            // dropped by the world (bus runs only)
  // Set if the scorer refused one of the vehicle's own samples (bus runs
  // only): the first reason, naming the field and value. Scored `rejected`.
  std::optional<std::string> rejected_reason;
  double end_t_s = 0.0;                         // mission time when the vehicle stopped
  // Mission time at the start of the first period the vehicle answered in
  // Return-Home (or Done): its search was over — every declarator had
  // declared, or a cooperative declaration ended it
  // (cooperation.declaration_ends_search). Absent if it searched to the end.
  std::optional<double> search_over_t_s;
  // Smallest distance in the plane to another vehicle at the same world step
  // (closest_approach.h); absent without another vehicle in the run.
  std::optional<double> closest_neighbour_m;
  std::vector<TracePoint> trace;                // only when RunOptions::record_trace

  bool operator==(const VehicleRunResult& o) const {
    return id == o.id && declarators == o.declarators && declarations == o.declarations &&
           lcdps == o.lcdps && first_near_source_t_s == o.first_near_source_t_s &&
           mission_complete == o.mission_complete && lost == o.lost && rejected_reason == o.rejected_reason &&
           end_t_s == o.end_t_s && search_over_t_s == o.search_over_t_s &&
           closest_neighbour_m == o.closest_neighbour_m && trace == o.trace;
  }
};

struct RunResult {
  std::uint32_t run_index = 0;
  std::uint64_t run_seed = 0;
  double end_t_s = 0.0;  // mission time when the run stopped
  std::vector<VehicleRunResult> vehicles;

  bool operator==(const RunResult& o) const {
    return run_index == o.run_index && run_seed == o.run_seed && end_t_s == o.end_t_s &&
           vehicles == o.vehicles;
  }
};

}  // namespace plume::scenarios
