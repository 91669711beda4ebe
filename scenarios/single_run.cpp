// run_single() on the pure cores: no bus, one thread. A plain driver of the
// world's lock-step period (world/period.h) and the vehicle agents.

#include "scenarios/single_run.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <string_view>
#include <utility>
#include <vector>

#include "scenarios/agent_assembly.h"
#include "vehicles/vehicle_key.h"
#include "scenarios/closest_approach.h"
#include "scenarios/external_vehicles.h"
#include "vehicles/vehicle_agent.h"
#include "world/instrument.h"
#include "world/period.h"
#include "world/plume_model.h"
#include "world/run_seeds.h"

namespace plume::scenarios {

std::uint64_t run_seed_for(const Scenario& scenario, std::uint32_t run_index) {
  return world::run_seed_for(scenario.master_seed, run_index);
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
      : agent(spec.agent, mission, make_agent_parts(spec)),
        instrument(instruments, world::instrument_seed_for(run_seed, spec.id), spec.depth_m),
        near(scoring.source_m, scoring.success_radius_m),
        poses(static_cast<std::size_t>(n_steps)),
        track_m(static_cast<std::size_t>(n_steps)),
        step_samples(static_cast<std::size_t>(n_steps)),
        samples(static_cast<std::size_t>(n_steps)) {}

  vehicles::VehicleAgent agent;
  world::Instrument instrument;
  ProximityTracker near;
  std::vector<vehicles::Pose> poses;            // the agent's plan for the period
  std::vector<Eigen::Vector2d> track_m;         // ... as the world samples it
  std::vector<world::StepSample> step_samples;  // what the world measured there
  std::vector<vehicles::Sample> samples;        // ... as the agent absorbs it
  std::vector<Eigen::Vector2d> neighbours_m;    // for the next period, from the last one
};

// What a vehicle published while absorbing one period, for the others to take
// before absorbing the next (the world service's relay, world/service/swarm_relay.h).
struct SharedLcdp {
  std::size_t from = 0;  // slot
  vehicles::Lcdp lcdp;
};
struct SharedDeclaration {
  std::size_t from = 0;
  std::string_view declarator;
};

}  // namespace

RunResult run_single(const Scenario& scenario, std::uint32_t run_index, std::uint64_t run_seed,
                     const RunOptions& options) {
  refuse_external_vehicles(scenario, "the direct loop");
  world::PlumeModel plume(scenario.world, world::plume_seed_for(run_seed));
  const std::uint64_t spin_steps = spin_up_steps(scenario);
  for (std::uint64_t i = 0; i < spin_steps; ++i) plume.step();

  const double t_start_s = plume.time_s();
  const double dt_s = scenario.world.dt_s;
  const int n_steps = steps_per_period(scenario);
  const ScoringParams scoring = scoring_params(scenario);
  const world::Area& area = scenario.world.area;
  const world::MissionWindow window{t_start_s, scenario.mission.t_max_s, n_steps * dt_s};

  RunResult result;
  result.run_index = run_index;
  result.run_seed = run_seed;
  std::vector<std::unique_ptr<Slot>> slots;  // scenario order, as result.vehicles
  for (const VehicleSpec& spec : scenario.vehicles) {
    vehicles::MissionContext mission;
    mission.home_m = spec.home_m;
    mission.t_start_s = t_start_s;
    mission.t_max_s = scenario.mission.t_max_s;
    mission.vehicle_key = vehicles::vehicle_key(spec.id);
    mission.area_m = Eigen::AlignedBox2d(Eigen::Vector2d(area.x_min_m, area.y_min_m),
                                         Eigen::Vector2d(area.x_max_m, area.y_max_m));
    slots.push_back(std::make_unique<Slot>(spec, mission, scenario.instruments, run_seed, scoring, n_steps));
    VehicleRunResult v;
    v.id = spec.id;
    v.declarators = declarator_names(spec);
    result.vehicles.push_back(std::move(v));
  }

  // The period's vehicles go to the world in vehicle-id order (neighbours
  // are listed in it); members[i] is the slot of period[i].
  std::vector<std::size_t> by_id(slots.size());
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  std::sort(by_id.begin(), by_id.end(),
            [&](std::size_t a, std::size_t b) { return scenario.vehicles[a].id < scenario.vehicles[b].id; });
  std::vector<world::PeriodVehicle> period;
  std::vector<std::size_t> members;
  period.reserve(slots.size());
  members.reserve(slots.size());
  for (auto& s : slots) s->neighbours_m.reserve(slots.size());
  ClosestApproach closest(slots.size());
  std::vector<std::uint32_t> vehicle_keys;  // by slot, as the bus components compute them from the id
  for (const VehicleSpec& spec : scenario.vehicles) vehicle_keys.push_back(vehicles::vehicle_key(spec.id));
  // Published while absorbing the last period (by vehicle id, then order), and this one's.
  std::vector<SharedLcdp> shared_lcdps, next_lcdps;
  std::vector<SharedDeclaration> shared_declarations, next_declarations;

  while (!window.over(plume.time_s())) {
    period.clear();
    members.clear();
    for (const std::size_t k : by_id) {
      Slot& s = *slots[k];
      if (s.agent.mission_complete()) continue;
      s.agent.set_neighbours(s.neighbours_m.data(), static_cast<int>(s.neighbours_m.size()));
      s.agent.plan_period(n_steps, dt_s, s.poses.data());
      for (int j = 0; j < n_steps; ++j) s.track_m[static_cast<std::size_t>(j)] = s.poses[static_cast<std::size_t>(j)].p_m;
      period.push_back({&s.instrument, s.track_m.data(), s.track_m.size(), s.step_samples.data()});
      members.push_back(k);
    }
    if (period.empty()) break;

    world::advance_period(plume, n_steps, period.data(), period.size());
    next_lcdps.clear();
    next_declarations.clear();
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (std::size_t o = i + 1; o < members.size(); ++o) {
        closest.observe_pair(members[i], members[o], period[i].track_m, period[o].track_m,
                             static_cast<std::size_t>(n_steps));
      }
    }

    for (std::size_t i = 0; i < members.size(); ++i) {
      const std::size_t k = members[i];
      Slot& s = *slots[k];
      VehicleRunResult& out = result.vehicles[k];
      for (std::size_t j = 0; j < s.poses.size(); ++j) {
        const vehicles::Pose& pose = s.poses[j];
        const world::StepSample& m = s.step_samples[j];
        s.samples[j] = {m.t_s, m.reading.detected, m.reading.concentration, m.reading.flow_measured_mps};
        const double t_s = mission_time_s(pose.t_s, t_start_s, dt_s);
        s.near.observe(t_s, pose.p_m);
        if (options.record_trace) {
          out.trace.push_back({t_s, pose.p_m, pose.heading_rad, static_cast<std::uint8_t>(s.agent.mode()),
                               m.reading.detected, m.reading.concentration});
        }
      }
      s.neighbours_m.clear();
      world::for_each_neighbour(period.data(), period.size(), i, n_steps, [&](std::size_t o, std::size_t j) {
        s.neighbours_m.push_back(period[o].track_m[j]);
      });

      for (const SharedLcdp& l : shared_lcdps) {
        if (l.from == k) continue;
        vehicles::Lcdp from = l.lcdp;
        from.vehicle_key = vehicle_keys[l.from];
        s.agent.add_swarm_lcdp(from);
      }
      for (const SharedDeclaration& d : shared_declarations)
        if (d.from != k) s.agent.add_swarm_declaration(d.declarator);
      s.agent.absorb(s.samples.data(), n_steps);
      for (const vehicles::Lcdp& l : s.agent.new_lcdps()) {
        out.lcdps.push_back({mission_time_s(l.t_s, t_start_s, dt_s), l.p_m, l.flow_direction_rad, l.contact_leaf});
        next_lcdps.push_back({k, l});
      }
      for (const vehicles::Declaration& d : s.agent.new_declarations()) {
        out.declarations.push_back({std::string(d.declarator), mission_time_s(d.t_s, t_start_s, dt_s), d.p_m, d.lcdps_used});
        next_declarations.push_back({k, d.declarator});
      }
      s.agent.clear_events();
      out.end_t_s = mission_time_s(s.agent.time_s(), t_start_s, dt_s);
      if (!out.search_over_t_s && search_over(s.agent.mode())) out.search_over_t_s = out.end_t_s;
    }
    // members is in vehicle-id order, so these are too (the relay's order).
    std::swap(shared_lcdps, next_lcdps);
    std::swap(shared_declarations, next_declarations);
  }

  for (std::size_t k = 0; k < slots.size(); ++k) {
    result.vehicles[k].first_near_source_t_s = slots[k]->near.first_t_s();
    result.vehicles[k].mission_complete = slots[k]->agent.mission_complete();
    result.vehicles[k].closest_neighbour_m = closest.of(k);
  }
  result.end_t_s = mission_time_s(plume.time_s(), t_start_s, dt_s);
  return result;
}

}  // namespace plume::scenarios
