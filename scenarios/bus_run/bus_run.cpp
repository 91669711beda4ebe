#include "scenarios/bus_run/bus_run.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/inprocess_bus.h"
#include "scenarios/agent_assembly.h"
#include "scenarios/external_vehicles.h"

namespace plume::scenarios {

std::string run_id_for(const Scenario& scenario, std::uint32_t run_index) {
  return scenario.name + "/" + std::to_string(run_index);
}

namespace {
double mission_start_s(const Scenario& scenario) {
  return static_cast<double>(spin_up_steps(scenario)) * scenario.world.dt_s;
}
}  // namespace

world::WorldServiceConfig world_config(const Scenario& scenario, std::uint32_t run_index, std::uint64_t run_seed) {
  world::WorldServiceConfig wc;
  wc.plume = scenario.world;
  wc.instrument = scenario.instruments;
  wc.run_id = run_id_for(scenario, run_index);
  wc.scenario_name = scenario.name;
  wc.run_index = run_index;
  wc.run_seed = run_seed;
  wc.spin_up_s = mission_start_s(scenario);
  wc.t_max_s = scenario.mission.t_max_s;
  wc.steps_per_period = steps_per_period(scenario);
  wc.expected_vehicles = scenario.vehicles.size();
  for (const auto& v : scenario.vehicles) {
    wc.vehicle_depth_m[v.id] = v.depth_m;
    wc.vehicle_ids.push_back(v.id);
    wc.vehicle_declarators[v.id] = declarator_names(v);
    plume_msgs::msg::VehicleAssignment a;
    a.vehicle_id(v.id);
    a.home_x_m(v.home_m.x());
    a.home_y_m(v.home_m.y());
    a.speed_max_mps(v.agent.autopilot.speed_command_max_mps);
    a.min_separation_m(v.agent.avoidance.min_separation_m);
    a.external(v.external);
    for (const auto& name : declarator_names(v)) a.declarators().push_back(name);
    wc.assignments.push_back(std::move(a));
  }
  wc.expected_observers = 1;  // the run recorder
  wc.snapshot_period_s = 1.0; // PlumeSnapshot at 1 Hz for viewers
  return wc;
}

vehicles::VehicleComponentConfig vehicle_config(const Scenario& scenario, std::uint32_t run_index,
                                                const VehicleSpec& vehicle) {
  vehicles::VehicleComponentConfig vc;
  vc.id = vehicle.id;
  vc.run_id = run_id_for(scenario, run_index);
  vc.home_m = vehicle.home_m;
  vc.agent = vehicle.agent;
  vc.parts = [vehicle] { return make_agent_parts(vehicle); };
  return vc;
}

RunRecorderConfig recorder_config(const Scenario& scenario, std::uint32_t run_index, std::uint64_t run_seed) {
  RunRecorderConfig rc;
  rc.run_id = run_id_for(scenario, run_index);
  rc.run_index = run_index;
  rc.run_seed = run_seed;
  rc.t_start_s = mission_start_s(scenario);
  rc.dt_s = scenario.world.dt_s;
  rc.scoring = scoring_params(scenario);
  for (const auto& v : scenario.vehicles) rc.vehicles.emplace_back(v.id, declarator_names(v));
  return rc;
}

RunResult run_on_bus(components::Bus& bus, const Scenario& scenario, std::uint32_t run_index,
                     std::uint64_t run_seed, const BusRunOptions& options) {
  world::WorldServiceConfig wc = world_config(scenario, run_index, run_seed);
  wc.lockstep.answer_timeout = options.answer_timeout;
  // Each component speaks through its own view of the bus (its own origin
  // on the in-process bus), so the world's and scorer's sender checks run
  // in every batch as they do across processes.
  world::WorldService world(bus.participant("world"), wc);

  // The recorder subscribes before the vehicles, so on the synchronous
  // in-process bus it sees each reading before the answer it causes.
  RunRecorderConfig rc = recorder_config(scenario, run_index, run_seed);
  rc.record_trace = options.run.record_trace;
  RunRecorder recorder(bus.participant("scorer"), rc);

  std::vector<std::unique_ptr<vehicles::VehicleComponent>> fleet;
  for (const auto& v : scenario.vehicles) {
    if (v.external) continue;  // another program's; the world waits for it to announce
    fleet.push_back(
        std::make_unique<vehicles::VehicleComponent>(bus.participant("vehicle/" + v.id), vehicle_config(scenario, run_index, v)));
  }

  std::vector<components::Component*> all{&world, &recorder};
  for (auto& v : fleet) all.push_back(v.get());
  const auto deadline = components::Component::Clock::now() + options.wall_limit;
  if (!components::spin_until_finished(bus, all, {&world, &recorder}, deadline)) {
    throw std::runtime_error("run " + wc.run_id + " did not finish within " +
                             std::to_string(options.wall_limit.count()) + " s of wall time");
  }
  if (recorder.gap()) throw std::runtime_error("run " + wc.run_id + ": " + *recorder.gap());
  return recorder.result();
}

RunResult run_single_inprocess(const Scenario& scenario, std::uint32_t run_index, std::uint64_t run_seed,
                               const RunOptions& options) {
  refuse_external_vehicles(scenario, "the in-process bus");
  components::InProcessBus bus;
  BusRunOptions o;
  o.run = options;
  return run_on_bus(bus, scenario, run_index, run_seed, o);
}

}  // namespace plume::scenarios
