// One world and three vehicles in four processes over Fast DDS shared memory,
// lock-step: simulated seconds per wall second, with the control period at
// 0.1 s (10 samples per exchange) and at dt (every step an exchange); and the
// same scenario on the in-process bus in the same benchmark run. And the
// swarm's scale: 1, 3, 10 and 32 vehicles (one process each), over DDS and
// on the in-process bus, with the cost of each added vehicle.
//   build/bin/bench_bus_run --benchmark_counters_tabular=true
//   build/bin/bench_bus_run --benchmark_filter=BM_SwarmScale --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "components/inprocess_bus.h"
#include "components/process/child_process.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/scenario_loader.h"

namespace fs = std::filesystem;
namespace ps = plume::scenarios;

namespace {

constexpr double kMissionS = 200.0;

std::string scenario_file(double control_period_s) {
  const fs::path p = fs::temp_directory_path() /
                     ("plume-bench-" + std::to_string(getpid()) + "-" + std::to_string(control_period_s) + ".json");
  nlohmann::json j = {
      {"name", "bench3"},
      {"vehicles", {{{"id", "auv1"}, {"home_m", {80.0, -30.0}}},
                    {{"id", "auv2"}, {"home_m", {80.0, 30.0}}},
                    {{"id", "auv3"}, {"home_m", {95.0, 0.0}}}}},
      {"mission", {{"t_max_s", kMissionS}, {"spin_up_s", 10.0}, {"control_period_s", control_period_s}}},
      {"runs", 1},
      {"master_seed", 5}};
  std::ofstream(p) << j.dump();
  return p.string();
}

// n vehicles auv00.. on a grid of homes 5 m x 12 m apart down-flow of the source.
std::string swarm_file(int n, double mission_s) {
  const fs::path p = fs::temp_directory_path() /
                     ("plume-bench-swarm-" + std::to_string(getpid()) + "-" + std::to_string(n) + ".json");
  nlohmann::json vehicles = nlohmann::json::array();
  for (int i = 0; i < n; ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "auv%02d", i);
    vehicles.push_back({{"id", id}, {"home_m", {60.0 + 5.0 * (i % 8), -42.0 + 12.0 * (i / 8)}}});
  }
  nlohmann::json j = {{"name", "bench_swarm"},
                      {"vehicles", vehicles},
                      {"mission", {{"t_max_s", mission_s}, {"spin_up_s", 10.0}}},
                      {"runs", 1},
                      {"master_seed", 5}};
  std::ofstream(p) << j.dump();
  return p.string();
}

std::vector<std::string> vehicle_ids(const std::string& scenario) {
  std::vector<std::string> ids;
  for (const auto& v : ps::load_scenario_file(scenario).vehicles) ids.push_back(v.id);
  return ids;
}

// Runs the world and every vehicle as processes once; returns (simulated s,
// wall s) of the mission as the world reports them.
std::pair<double, double> run_processes(const std::string& scenario, std::uint32_t domain) {
  const std::string out = fs::temp_directory_path() / ("plume-bench-world-" + std::to_string(getpid()) + ".txt");
  auto cmd = [&](const char* what) {
    return std::vector<std::string>{PLUME_EXE, what, scenario, "--domain", std::to_string(domain)};
  };
  auto world_cmd = cmd("world");
  world_cmd.insert(world_cmd.end(), {"--observers", "0"});
  plume::components::ChildProcess world(world_cmd, out);
  std::vector<std::unique_ptr<plume::components::ChildProcess>> vehicles;
  for (const std::string& id : vehicle_ids(scenario)) {
    auto c = cmd("vehicle");
    c.insert(c.end(), {"--id", id});
    vehicles.push_back(std::make_unique<plume::components::ChildProcess>(c));
  }
  if (world.wait() != 0) return {0.0, 0.0};
  for (auto& v : vehicles) v->wait();
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string s = text.str();
  if (!std::regex_search(s, m, std::regex(R"(([0-9.]+) simulated s in ([0-9.]+) wall s)"))) return {0.0, 0.0};
  return {std::stod(m[1]), std::stod(m[2])};
}

std::pair<double, double> run_inprocess(const std::string& scenario) {
  const ps::Scenario s = ps::load_scenario_file(scenario);
  plume::components::InProcessBus bus;
  const auto t0 = std::chrono::steady_clock::now();
  const ps::RunResult r = ps::run_on_bus(bus, s, 0, ps::run_seed_for(s, 0), ps::BusRunOptions{});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {r.end_t_s, wall};
}

// Simulated and wall seconds summed over the iterations, across processes
// (dds) and on the in-process bus; false if the world process failed.
struct Totals {
  double sim = 0, wall = 0, ip_sim = 0, ip_wall = 0;
};

bool measure(benchmark::State& state, const std::string& scenario, Totals& t) {
  for (auto _ : state) {
    const auto [s, w] = run_processes(scenario, 150 + static_cast<std::uint32_t>(getpid() % 50));
    if (w <= 0) {
      state.SkipWithError("the world process failed");
      return false;
    }
    t.sim += s;
    t.wall += w;
    state.SetIterationTime(w);
    const auto [s2, w2] = run_inprocess(scenario);
    t.ip_sim += s2;
    t.ip_wall += w2;
  }
  state.counters["sim_s_per_wall_s_dds"] = t.sim / t.wall;
  state.counters["sim_s_per_wall_s_inprocess"] = t.ip_sim / t.ip_wall;
  return true;
}

void BM_ThreeVehiclesFourProcesses(benchmark::State& state) {
  const double period_s = state.range(0) / 100.0;
  Totals t;
  if (!measure(state, scenario_file(period_s), t)) return;
  state.counters["control_period_s"] = period_s;
  state.counters["inprocess_over_dds"] = (t.ip_sim / t.ip_wall) / (t.sim / t.wall);
}
BENCHMARK(BM_ThreeVehiclesFourProcesses)->Arg(10)->Arg(1)->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);

// Simulated mission seconds per wall second with n vehicles (control period
// 0.1 s), each in its own process over DDS shared memory and all on the
// in-process bus; *_wall_ms_per_vehicle_sim_s is the wall time one vehicle
// adds to a simulated second (wall / simulated / n).
void BM_SwarmScale(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Totals t;
  if (!measure(state, swarm_file(n, 60.0), t)) return;
  state.counters["vehicles"] = n;
  state.counters["dds_wall_ms_per_vehicle_sim_s"] = 1000.0 * t.wall / t.sim / n;
  state.counters["inprocess_wall_ms_per_vehicle_sim_s"] = 1000.0 * t.ip_wall / t.ip_sim / n;
}
BENCHMARK(BM_SwarmScale)->Arg(1)->Arg(3)->Arg(10)->Arg(32)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
