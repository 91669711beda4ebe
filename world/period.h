#pragma once
// One lock-step control period of the world (DESIGN.md "Lock-step time") —
// its only implementation. The world service adapts messages to it and the
// direct loop (scenarios/single_run.cpp) drives it with the vehicle cores, so
// there is no second copy of the physics to keep equal.
//
// Each vehicle has said where it will be at each world step of the period.
// The plume advances steps_per_period steps of dt; before every step each
// vehicle's instrument samples the plume at that vehicle's point for the
// step, so sample j belongs to time t_j, the world time before step j.

#include <cstddef>

#include <Eigen/Core>

#include "world/instrument.h"
#include "world/plume_model.h"

namespace plume::world {

// What one vehicle's instrument measured at one world step of a period.
struct StepSample {
  double t_s = 0.0;  // world time of the step (before it), seconds
  InstrumentReading reading;
};

// One vehicle's part in a period.
struct PeriodVehicle {
  Instrument* instrument = nullptr;
  // Planned positions, one per world step from the period's first. A track
  // shorter than the period holds its last point (a paced world's stale
  // answer is a one-point track); at least one point.
  const Eigen::Vector2d* track_m = nullptr;
  std::size_t track_size = 0;
  StepSample* samples_out = nullptr;  // steps_per_period entries, written by advance_period()
};

// The point of a track of track_size points that world step `step` (0-based)
// of the period samples.
inline std::size_t track_index(std::size_t track_size, int step) {
  const auto j = static_cast<std::size_t>(step);
  return j < track_size ? j : track_size - 1;
}

// Samples every vehicle's instrument at its point for `step`, at the model's
// present time; does not advance the model.
void sample_vehicles(const PlumeModel& model, PeriodVehicle* vehicles, std::size_t count, int step);

// The period: steps_per_period times, sample every vehicle, then advance the
// plume one step. after_step(const PlumeModel&) runs after each world step
// (the world service publishes its snapshots there). No heap allocation of
// its own.
template <class AfterStep>
void advance_period(PlumeModel& model, int steps_per_period, PeriodVehicle* vehicles, std::size_t count,
                    AfterStep&& after_step) {
  for (int j = 0; j < steps_per_period; ++j) {
    sample_vehicles(model, vehicles, count, j);
    model.step();
    after_step(static_cast<const PlumeModel&>(model));
  }
}
void advance_period(PlumeModel& model, int steps_per_period, PeriodVehicle* vehicles, std::size_t count);

// A vehicle's neighbours for the next period (VehicleAgent::set_neighbours,
// SensorReading.neighbours): every OTHER vehicle of this period, in the
// order of `vehicles` — callers keep it in vehicle-id order, so no vehicle's
// view depends on the order answers arrived in — at its point of the
// period's last step. Calls visit(index into vehicles, index into that
// vehicle's track) for each. `self` is the vehicle's own index in `vehicles`,
// or `count` for a vehicle that took no part in the period.
template <class Visit>
void for_each_neighbour(const PeriodVehicle* vehicles, std::size_t count, std::size_t self, int steps_per_period,
                        Visit&& visit) {
  for (std::size_t o = 0; o < count; ++o) {
    if (o != self) visit(o, track_index(vehicles[o].track_size, steps_per_period - 1));
  }
}

// A run's mission window and its end-of-mission guard.
struct MissionWindow {
  double t_start_s = 0.0;   // world time at the end of the spin-up, when the vehicles leave home
  double t_max_s = 1000.0;  // mission time limit, seconds after t_start_s
  double period_s = 0.1;    // one control period: steps_per_period * dt_s

  // Agents stop themselves at T_max; this only bounds a run whose vehicles
  // do not: it is over once a whole period past T_max has gone (the 1e-9 s
  // absorbs the rounding of summed steps).
  bool over(double world_t_s) const { return world_t_s - t_start_s >= t_max_s + period_s - 1e-9; }
};

}  // namespace plume::world
