#pragma once
// One run of a scenario: spin up the plume, fly every vehicle in lock-step
// with the world at the mission's control period, stop when every vehicle has
// completed its mission or T_max has passed (DESIGN.md "Lock-step time").
//
// This is the seam between the batch and the simulation: batch_runner.cpp
// only calls run_single(). single_run.cpp drives the world's lock-step period
// (world/period.h) and the vehicle cores directly; scenarios/bus_run/
// implements the same signature over the component buses, where the world
// service drives the same period, and a test checks the buses give equal
// RunResults.

#include <cstdint>

#include "scenarios/run_result.h"
#include "scenarios/scenario.h"

namespace plume::scenarios {

struct RunOptions {
  bool record_trace = false;  // fill VehicleRunResult::trace (one point per world step)
};

RunResult run_single(const Scenario& scenario, std::uint32_t run_index, std::uint64_t run_seed,
                     const RunOptions& options);

// Run i's seed: world::run_seed_for(scenario.master_seed, i) (world/run_seeds.h
// derives the plume's and each instrument's from it).
std::uint64_t run_seed_for(const Scenario& scenario, std::uint32_t run_index);

// Mission time (seconds since the vehicles left home) of a world time, snapped
// to whole world steps so every implementation prints the same numbers.
double mission_time_s(double world_t_s, double t_start_s, double dt_s);

}  // namespace plume::scenarios
