#pragma once
// The data of a mission figure (the paper's Fig. 5), re-simulated from the
// results folder. The world core is deterministic given the scenario and the
// run seed (scenarios/single_run.h), so the plume at any moment of a run is
// stepped again exactly, and run_single() gives the run's LCDPs, which no
// results file holds. What the folder records (the trace CSV, runs.jsonl) is
// drawn as recorded; the replay is checked against it and any disagreement is
// reported on the page, never hidden.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/report/results_folder.h"
#include "scenarios/run_result.h"
#include "world/plume_model.h"

namespace plume::scenarios::report {

struct FilamentDot {
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();
  // Radius within which this filament alone keeps the concentration above the
  // detection threshold: R sqrt(2 ln(c / threshold)), from the Gaussian kernel.
  double footprint_m = 0.0;
  double concentration_per_cm3 = 0.0;  // at the filament's centre (all filaments)
};

struct FlowArrow {
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();  // grid node
  Eigen::Vector2d u_mps = Eigen::Vector2d::Zero();
};

struct PlumeSnapshot {
  double mission_t_s = 0.0;
  double depth_m = 0.0;                // the horizontal slice drawn, m, positive down
  std::vector<FilamentDot> filaments;  // above-threshold filaments near the slice, weakest first
  std::vector<FlowArrow> flow;         // every grid node
};

// Filaments farther than this many radii R from the slice are not drawn.
inline constexpr double kSliceHalfWidthRadii = 3.0;

// The plume as it is now in the horizontal slice at `depth_m`: filaments
// within kSliceHalfWidthRadii radii of the slice whose centre, projected
// onto it, is above `threshold_per_cm3`; and the flow at the grid nodes.
PlumeSnapshot snapshot_of(const world::PlumeModel& plume, double mission_t_s, double threshold_per_cm3,
                          double depth_m);

// The plume of the run with `run_seed` at each of `mission_times_s`
// (ascending), from one re-simulation.
std::vector<PlumeSnapshot> plume_snapshots(const Scenario& scenario, std::uint64_t run_seed,
                                           const std::vector<double>& mission_times_s);

struct MissionVehicle {
  std::string id;
  Eigen::Vector2d home_m = Eigen::Vector2d::Zero();
  std::vector<TracePoint> trace;
  std::vector<LcdpRecord> lcdps;
  std::vector<DeclarationRecord> declarations;  // first per declarator, as scored
};

struct Mission {
  std::uint32_t run_index = 0;
  std::uint64_t run_seed = 0;
  std::vector<MissionVehicle> vehicles;
  Eigen::Vector2d source_m = Eigen::Vector2d::Zero();
  world::Area area;
  double success_radius_m = 10.0;
  double detection_threshold_per_cm3 = 100.0;  // the instruments' (grey scale starts here)
  std::optional<double> first_declaration_t_s;
  double end_t_s = 0.0;
  bool trajectory_from_trace = false;  // the folder's trace CSVs, else the replay's
  std::vector<std::string> warnings;   // replay disagrees with the recorded results
};

// Replays run `run_index` of the folder (one of its scored runs). Throws
// std::runtime_error if the folder has no such run.
Mission replay_mission(const ResultsFolder& folder, std::uint32_t run_index);

}  // namespace plume::scenarios::report
