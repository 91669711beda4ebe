#include "scenarios/bus_run/process_run.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "components/process/child_process.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/bus_run/domain_claim.h"
#include "scenarios/bus_run/run_result_json.h"

namespace plume::scenarios {

namespace fs = std::filesystem;

namespace {
constexpr auto kSecureStartGap = std::chrono::milliseconds(300);
}  // namespace

std::string self_executable() { return fs::read_symlink("/proc/self/exe").string(); }

RunResult run_in_processes(const ProcessRunOptions& o, const Scenario& scenario, std::uint32_t run_index,
                           std::uint64_t run_seed, const RunOptions& run_options) {
  const std::string exe = o.plume_exe.empty() ? self_executable() : o.plume_exe;
  const DomainClaim claim(o.domain_base, run_index, std::chrono::minutes(10), o.domain_lock_dir);
  const std::uint32_t domain = claim.domain();
  const fs::path scratch = o.scratch_dir.empty() ? fs::temp_directory_path() : o.scratch_dir;
  fs::create_directories(scratch);
  const fs::path result_file =
      scratch / ("plume-run-" + std::to_string(getpid()) + "-" + std::to_string(run_index) + ".json");
  fs::remove(result_file);
  struct RemoveOnExit {
    fs::path path;
    ~RemoveOnExit() {
      std::error_code ignored;
      fs::remove(path, ignored);
    }
  } remove_result{result_file};

  // External vehicles are other programs, most likely of another DDS
  // vendor: they cannot join over Fast DDS's shared memory, so such a run
  // goes over UDP (idl/README.md, "Discovery").
  const std::vector<std::string> external = external_vehicle_ids(scenario);
  const std::string transport = external.empty() ? o.transport : "udp";
  auto common = [&](const char* command) {
    std::vector<std::string> argv{exe, command, o.scenario_path, "--run", std::to_string(run_index),
                                  "--seed", std::to_string(scenario.master_seed), "--domain",
                                  std::to_string(domain), "--transport", transport,
                                  "--startup-timeout", std::to_string(o.startup_timeout_s)};
    if (o.ros2) argv.push_back("--ros2");
    if (!o.peers.empty()) argv.insert(argv.end(), {"--peers", o.peers});
    if (!o.discovery_server.empty()) argv.insert(argv.end(), {"--discovery-server", o.discovery_server});
    if (!o.security_dir.empty()) argv.insert(argv.end(), {"--security", o.security_dir});
    return argv;
  };
  (void)run_seed;  // the processes derive it from (master seed, run index), as run_seed_for does

  auto score_argv = common("score");
  score_argv.insert(score_argv.end(), {"--result", result_file.string()});
  if (run_options.record_trace) score_argv.push_back("--trace");
  auto world_argv = common("world");
  world_argv.insert(world_argv.end(), {"--answer-timeout", std::to_string(o.answer_timeout_s), "--observers",
                                       std::to_string(o.observers)});

  // Under DDS Security two Fast DDS 2.9 participants that discover each other
  // at the same instant sometimes never finish their authentication
  // handshake (measured by hand: 2 runs of 12 stalled with every process
  // started at once, 0 of 15 with 300 ms between starts), so secure runs start
  // their processes a moment apart.
  const auto pause = [&] {
    if (!o.security_dir.empty()) std::this_thread::sleep_for(kSecureStartGap);
  };
  components::ChildProcess scorer(score_argv);
  pause();
  components::ChildProcess world(world_argv);
  std::vector<std::unique_ptr<components::ChildProcess>> vehicles;
  for (const auto& v : scenario.vehicles) {
    if (v.external) continue;
    pause();
    auto argv = common("vehicle");
    argv.insert(argv.end(), {"--id", v.id});
    vehicles.push_back(std::make_unique<components::ChildProcess>(argv));
  }

  std::string external_text;
  for (const auto& id : external) external_text += (external_text.empty() ? "" : ", ") + id;
  if (!external.empty()) {
    // What the operators of the external vehicles need to join this run.
    std::fprintf(stderr, "%s run %u: DDS domain %u (UDP), run id %s: waiting up to %g s for external vehicle%s %s\n",
                 scenario.name.c_str(), run_index, domain, run_id_for(scenario, run_index).c_str(),
                 o.startup_timeout_s, external.size() == 1 ? "" : "s", external_text.c_str());
  }

  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::milliseconds(static_cast<std::int64_t>((o.wall_limit_s + o.startup_timeout_s) * 1000));
  int world_status = -1, scorer_status = -1;
  while (world_status < 0 || scorer_status < 0) {
    if (world_status < 0) world_status = world.poll();
    if (scorer_status < 0) scorer_status = scorer.poll();
    if (world_status > 0 || scorer_status > 0) break;
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const std::string what = scenario.name + " run " + std::to_string(run_index) + " (domain " +
                           std::to_string(domain) + ")";
  // The first component to fail is the cause: a scorer that gave up first
  // leaves the world still waiting, which is not the world's fault.
  if (scorer_status > 0 && world_status < 0) {
    throw std::runtime_error(what + ": the scorer process failed with status " + std::to_string(scorer_status) +
                             " while the world was still running");
  }
  if (world_status != 0) {
    throw std::runtime_error(what + ": the world process " +
                             (world_status < 0 ? "did not finish in time" : "failed with status " +
                                                                                 std::to_string(world_status)) +
                             (external.empty() ? "" : " (it waits for the external vehicles " + external_text +
                                                          "; its message above names any that never came)"));
  }
  if (scorer_status != 0) {
    throw std::runtime_error(what + ": the scorer process " +
                             (scorer_status < 0 ? "did not finish in time" : "failed with status " +
                                                                                  std::to_string(scorer_status)));
  }
  for (auto& v : vehicles) {
    // Vehicles leave once the world reports the end; one that died is lost, not an error.
    const auto wait_until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (v->poll() < 0 && std::chrono::steady_clock::now() < wait_until)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }

  std::ifstream in(result_file);
  if (!in) throw std::runtime_error(what + ": the scorer wrote no result to " + result_file.string());
  try {
    return nlohmann::json::parse(in).get<RunResult>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(what + ": the scorer's result " + result_file.string() + " is not a run result: " +
                             e.what());
  }
}

}  // namespace plume::scenarios
