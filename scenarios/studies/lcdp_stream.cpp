// lcdp_stream: every vehicle's LCDPs, declarations and a sampled track for
// runs of a scenario, one JSON line per run, in run order — the input of
// scripts/cooperative_rules.py, which replays candidate cooperative
// declaration rules on the swarm's LCDP stream offline (scenarios/studies/
// README.md). The runs are those `plume run` makes (run_single(), the same
// seeds); nothing here is scored or written to a results folder.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/scenario_loader.h"
#include "scenarios/single_run.h"

namespace {

using plume::scenarios::RunResult;
using plume::scenarios::VehicleRunResult;

nlohmann::json vehicle_line(const VehicleRunResult& v, double track_period_s) {
  nlohmann::json lcdps = nlohmann::json::array();
  for (const auto& l : v.lcdps) {
    lcdps.push_back({l.t_s, l.p_m.x(), l.p_m.y(), l.flow_direction_rad, l.contact_leaf});
  }
  nlohmann::json declarations = nlohmann::json::array();
  for (const auto& d : v.declarations) declarations.push_back({d.declarator, d.t_s, d.p_m.x(), d.p_m.y()});
  // The track, one point per track_period_s, plus every step where detection
  // changes (so a replay sees each contact and loss at its step).
  nlohmann::json track = nlohmann::json::array();
  double next_t_s = -1.0;
  bool last_detected = false;
  for (const auto& p : v.trace) {
    if (p.t_s + 1e-9 >= next_t_s || p.detected != last_detected) {
      track.push_back({p.t_s, p.p_m.x(), p.p_m.y(), p.detected ? 1 : 0, p.mode});
      if (p.t_s + 1e-9 >= next_t_s) next_t_s = p.t_s + track_period_s;
    }
    last_detected = p.detected;
  }
  nlohmann::json line = {{"id", v.id},
                         {"near_source_t_s", v.first_near_source_t_s ? nlohmann::json(*v.first_near_source_t_s)
                                                                     : nlohmann::json(nullptr)},
                         {"end_t_s", v.end_t_s},
                         {"lcdps", lcdps},
                         {"declarations", declarations},
                         {"track", track}};
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Each run's LCDP stream (and sampled tracks) as JSON lines, for offline study of declaration rules"};
  std::string scenario_path;
  std::uint32_t runs = 100;
  std::uint32_t first_run = 0;
  unsigned jobs = 2;
  double track_period_s = 0.5;
  app.add_option("scenario", scenario_path, "Scenario file")->required()->check(CLI::ExistingFile);
  app.add_option("--runs", runs, "Number of runs")->check(CLI::Range(1u, 100000u));
  app.add_option("--first-run", first_run, "Index of the first run");
  app.add_option("--jobs", jobs, "Worker threads")->check(CLI::Range(1u, 256u));
  app.add_option("--track-period-s", track_period_s, "Track sampling period (s)")->check(CLI::Range(0.01, 100.0));
  CLI11_PARSE(app, argc, argv);

  plume::scenarios::Scenario scenario;
  try {
    scenario = plume::scenarios::load_scenario_file(scenario_path);
  } catch (const std::exception& e) {
    std::cerr << "lcdp_stream: " << e.what() << "\n";
    return 2;
  }

  // Runs are taken in order by the workers; lines are written in run order.
  std::vector<std::string> lines(runs);
  std::vector<bool> done(runs, false);
  std::atomic<std::uint32_t> next{0};
  std::uint32_t written = 0;
  std::mutex mutex;
  auto worker = [&] {
    for (;;) {
      const std::uint32_t k = next.fetch_add(1);
      if (k >= runs) return;
      const std::uint32_t index = first_run + k;
      plume::scenarios::RunOptions options;
      options.record_trace = true;
      const RunResult r = plume::scenarios::run_single(
          scenario, index, plume::scenarios::run_seed_for(scenario, index), options);
      nlohmann::json line = {{"run", index}, {"seed", r.run_seed}, {"end_t_s", r.end_t_s}};
      line["vehicles"] = nlohmann::json::array();
      for (const auto& v : r.vehicles) line["vehicles"].push_back(vehicle_line(v, track_period_s));
      std::lock_guard<std::mutex> lock(mutex);
      lines[k] = line.dump();
      done[k] = true;
      while (written < runs && done[written]) {
        std::cout << lines[written] << "\n";
        lines[written].clear();
        ++written;
      }
      std::cout.flush();
    }
  };
  std::vector<std::thread> threads;
  for (unsigned j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  return 0;
}
