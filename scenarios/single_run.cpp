// run_single() on the pure cores: no bus, one thread, the lock-step protocol
// of DESIGN.md done by direct calls.

#include "scenarios/single_run.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "vehicles/vehicle_agent.h"
#include "world/instrument.h"
#include "world/plume_model.h"
#include "world/random.h"

namespace plume::scenarios {

std::uint64_t run_seed_for(const Scenario& scenario, std::uint32_t run_index) {
  return world::derive_seed(scenario.master_seed, static_cast<std::uint64_t>(run_index));
}

// "world/plume" cannot be a vehicle id (ids have no '/'), so the plume's stream
// never coincides with an instrument's.
std::uint64_t plume_seed_for(std::uint64_t run_seed) { return world::derive_seed(run_seed, "world/plume"); }

std::uint64_t instrument_seed_for(std::uint64_t run_seed, const std::string& vehicle_id) {
  return world::derive_seed(run_seed, vehicle_id);
}

double mission_time_s(double world_t_s, double t_start_s, double dt_s) {
  const double steps = std::round((world_t_s - t_start_s) / dt_s);
  // With dt = 1/k (0.01 s) dividing by k gives the correctly rounded decimal.
  const double per_s = std::round(1.0 / dt_s);
  return std::fabs(per_s * dt_s - 1.0) < 1e-12 ? steps / per_s : steps * dt_s;
}

namespace {

struct Slot {
  Slot(const VehicleSpec& spec, const vehicles::MissionContext& mission, const world::InstrumentParams& instruments,
       std::uint64_t run_seed, const ScoringParams& scoring, int n_steps)
      : agent(spec.agent, mission),
        instrument(instruments, instrument_seed_for(run_seed, spec.id)),
        near(scoring.source_m, scoring.success_radius_m),
        poses(static_cast<std::size_t>(n_steps)),
        samples(static_cast<std::size_t>(n_steps)) {}

  vehicles::VehicleAgent agent;
  world::Instrument instrument;
  ProximityTracker near;
  std::vector<vehicles::Pose> poses;
  std::vector<vehicles::Sample> samples;
  bool active = false;
};

}  // namespace

RunResult run_single(const Scenario& scenario, std::uint32_t run_index, std::uint64_t run_seed,
                     const RunOptions& options) {
  world::PlumeModel plume(scenario.world, plume_seed_for(run_seed));
  const std::uint64_t spin_steps = spin_up_steps(scenario);
  for (std::uint64_t i = 0; i < spin_steps; ++i) plume.step();

  const double t_start_s = plume.time_s();
  const double dt_s = scenario.world.dt_s;
  const int n_steps = steps_per_period(scenario);
  const ScoringParams scoring = scoring_params(scenario);
  const world::Area& area = scenario.world.area;

  RunResult result;
  result.run_index = run_index;
  result.run_seed = run_seed;
  std::vector<std::unique_ptr<Slot>> slots;
  for (const VehicleSpec& spec : scenario.vehicles) {
    vehicles::MissionContext mission;
    mission.home_m = spec.home_m;
    mission.t_start_s = t_start_s;
    mission.t_max_s = scenario.mission.t_max_s;
    mission.area_m = Eigen::AlignedBox2d(Eigen::Vector2d(area.x_min_m, area.y_min_m),
                                         Eigen::Vector2d(area.x_max_m, area.y_max_m));
    slots.push_back(std::make_unique<Slot>(spec, mission, scenario.instruments, run_seed, scoring, n_steps));
    VehicleRunResult v;
    v.id = spec.id;
    v.declarators = declarator_names(spec);
    result.vehicles.push_back(std::move(v));
  }

  // Neighbours (VehicleAgent::set_neighbours): before period k, every other
  // vehicle sampled in period k−1, in vehicle-id order (slots are in scenario
  // order), at its last pose of k−1.
  std::vector<std::size_t> by_id(slots.size());
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  std::sort(by_id.begin(), by_id.end(),
            [&](std::size_t a, std::size_t b) { return scenario.vehicles[a].id < scenario.vehicles[b].id; });
  std::vector<Eigen::Vector2d> last_p_m(slots.size()), neighbours_m;
  std::vector<bool> sampled(slots.size(), false);
  neighbours_m.reserve(slots.size());

  // Every agent stops by itself at T_max; the bound only guards the loop.
  const double t_stop_s = t_start_s + scenario.mission.t_max_s + n_steps * dt_s;
  while (plume.time_s() < t_stop_s) {
    for (std::size_t k = 0; k < slots.size(); ++k) {
      sampled[k] = slots[k]->active;
      if (sampled[k]) last_p_m[k] = slots[k]->poses.back().p_m;
    }
    bool any = false;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      Slot& slot = *slots[k];
      slot.active = !slot.agent.mission_complete();
      if (slot.active) {
        neighbours_m.clear();
        for (const std::size_t o : by_id) {
          if (o != k && sampled[o]) neighbours_m.push_back(last_p_m[o]);
        }
        slot.agent.set_neighbours(neighbours_m.data(), static_cast<int>(neighbours_m.size()));
        slot.agent.plan_period(n_steps, dt_s, slot.poses.data());
      }
      any = any || slot.active;
    }
    if (!any) break;

    for (int j = 0; j < n_steps; ++j) {
      for (std::size_t k = 0; k < slots.size(); ++k) {
        Slot& s = *slots[k];
        if (!s.active) continue;
        const vehicles::Pose& pose = s.poses[static_cast<std::size_t>(j)];
        const world::InstrumentReading r = s.instrument.sample(plume, pose.p_m);
        s.samples[static_cast<std::size_t>(j)] = {pose.t_s, r.detected, r.concentration, r.flow_measured_mps};
        const double t_s = mission_time_s(pose.t_s, t_start_s, dt_s);
        s.near.observe(t_s, pose.p_m);
        if (options.record_trace) {
          result.vehicles[k].trace.push_back({t_s, pose.p_m, pose.heading_rad,
                                              static_cast<std::uint8_t>(s.agent.mode()), r.detected,
                                              r.concentration});
        }
      }
      plume.step();
    }

    for (std::size_t k = 0; k < slots.size(); ++k) {
      Slot& s = *slots[k];
      if (!s.active) continue;
      s.agent.absorb(s.samples.data(), n_steps);
      VehicleRunResult& out = result.vehicles[k];
      for (const vehicles::Lcdp& l : s.agent.new_lcdps()) {
        out.lcdps.push_back({mission_time_s(l.t_s, t_start_s, dt_s), l.p_m, l.flow_direction_rad, l.contact_leaf});
      }
      for (const vehicles::Declaration& d : s.agent.new_declarations()) {
        out.declarations.push_back({std::string(d.declarator), mission_time_s(d.t_s, t_start_s, dt_s), d.p_m, d.lcdps_used});
      }
      s.agent.clear_events();
      out.end_t_s = mission_time_s(s.agent.time_s(), t_start_s, dt_s);
    }
  }

  for (std::size_t k = 0; k < slots.size(); ++k) {
    result.vehicles[k].first_near_source_t_s = slots[k]->near.first_t_s();
    result.vehicles[k].mission_complete = slots[k]->agent.mission_complete();
  }
  result.end_t_s = mission_time_s(plume.time_s(), t_start_s, dt_s);
  return result;
}

}  // namespace plume::scenarios
