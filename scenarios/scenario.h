#pragma once
// A scenario: everything one batch needs, typed. Filled by scenario_loader
// from a JSON file checked against scenarios/scenario.schema.json; the
// defaults here and the schema's defaults are kept equal by a test.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/expectations.h"
#include "scenarios/scoring.h"
#include "vehicles/agent_params.h"
#include "world/plume_params.h"

namespace plume::scenarios {

struct MissionParams {
  double t_max_s = 1000.0;         // mission time limit T_max, s, in (0, 1e6]
  double spin_up_s = 60.0;         // plume spin-up before the vehicles leave home, s, in [0, 1e5]
  double control_period_s = 0.1;   // decision period, s; a whole number (1..1000) of world steps
};

// A registered part named by the scenario (declarator_registry.h,
// behavior_registry.h) with its params, defaults filled and checked.
struct NamedPart {
  std::string name;
  nlohmann::json params = nlohmann::json::object();
  bool operator==(const NamedPart& o) const { return name == o.name && params == o.params; }
};

struct VehicleSpec {
  std::string id = "auv1";                 // [A-Za-z0-9_-]{1,31} (DDS key string<32>), unique in the scenario
  Eigen::Vector2d home_m{80.0, -30.0};     // start and return point, m, inside the area
  std::optional<double> depth_m;           // instrument depth, m, positive down, in [0, 1e4]; none = the source depth
  vehicles::AgentParams agent;             // dynamics, autopilot, built-in behaviors, siz_t / siz_f
  // The declarators it runs, in order: its "declarators" list, or else
  // siz_t then siz_f as their keys enable them (agent.siz_t / siz_f then
  // stay disabled when listed: the list is the one place).
  std::vector<NamedPart> declarators;
  bool declarators_listed = false;         // from a "declarators" list
  std::optional<NamedPart> find_plume;     // "behaviors": a replaced layer; none: the built-in
  std::optional<NamedPart> reacquire_plume;
  // Flown by another program that joins each run over DDS as `id`
  // (idl/README.md); of `agent` only autopilot.speed_command_max_mps and
  // avoidance.min_separation_m apply, sent to it on plume/vehicle_assignment.
  // Its declarators and behaviors are its own: `declarators` stays empty.
  bool external = false;
  std::vector<std::string> external_declarators;  // its SourceDeclaration.declarator names (declarator_names)
};

struct Scenario {
  std::string name;                        // [A-Za-z0-9_.-]{1,48}; names the results folder and, with the run index, RunInfo.run_id (string<64>)
  std::string description;                 // free text
  world::PlumeParams world;
  world::InstrumentParams instruments;     // shared by every vehicle's instrument
  std::vector<VehicleSpec> vehicles;
  MissionParams mission;
  std::uint32_t runs = 1000;               // Monte-Carlo runs, in [1, 1e7]
  std::uint64_t master_seed = 20080601;    // run i uses derive_seed(master_seed, i)
  std::vector<Expectation> expect;         // checked after the batch (expectations.h); not part of its identity
};

// World steps per control period (control_period_s / dt_s, rounded) and in
// the spin-up.
int steps_per_period(const Scenario& scenario);
std::uint64_t spin_up_steps(const Scenario& scenario);

// The declarators a vehicle runs, in the order the agent installs them
// (e.g. "siz_t", "siz_f"), or an external vehicle's declarator_names; the
// scorer gives each one line per run.
std::vector<std::string> declarator_names(const VehicleSpec& vehicle);
// The swarm's separation-loss threshold: the least avoidance.min_separation_m
// of its vehicles (5 m by default).
double swarm_min_separation_m(const Scenario& scenario);
// Their parameters as Table I prints them, e.g. {"siz_f", "ε_F = 6 m, N_min = 6"}.
std::vector<std::pair<std::string, std::string>> declarator_labels(const VehicleSpec& vehicle);

// The ids of the scenario's external vehicles, in scenario order.
std::vector<std::string> external_vehicle_ids(const Scenario& scenario);

// Where the scorer puts the source, the mean-flow frame and T_max.
ScoringParams scoring_params(const Scenario& scenario);

}  // namespace plume::scenarios
