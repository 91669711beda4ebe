#include "scenarios/cli/scenario_commands.h"
#include "scenarios/cli/command_errors.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "components/cli/subcommand_registry.h"
#include "scenarios/batch_runner.h"
#include "scenarios/cli/duration_option.h"
#include "scenarios/cli/expectation_verdict.h"
#include "scenarios/results_files.h"
#include "scenarios/shard_from_environment.h"
#include "scenarios/scenario_loader.h"

namespace plume::scenarios {

namespace {

namespace fs = std::filesystem;

std::string utc_stamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

std::string opt_text(const std::optional<double>& v, const char* format) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, *v);
  return buf;
}

void print_summary(const fs::path& dir, const BatchResult& r) {
  std::printf("results: %s\n", dir.string().c_str());
  for (const auto& [name, m] : r.summary.by_declarator) {
    const std::string ended = m.search_ended ? "  search ended " + std::to_string(m.search_ended) : "";
    std::printf("  %-6s success %u/%u (%.1f%%)  spurious %u  over time %u%s  mean error %s m  "
                "within 2 m %u  mean T_D %s s\n",
                name.c_str(), m.success, m.runs, 100.0 * m.success_rate, m.spurious, m.over_time, ended.c_str(),
                opt_text(m.mean_error_m, "%.2f").c_str(), m.within_2m,
                opt_text(m.mean_time_to_declare_s, "%.1f").c_str());
  }
}

struct RunArgs {
  std::string scenario;
  std::optional<std::uint32_t> runs;
  std::optional<std::uint64_t> seed;
  unsigned jobs = 0;
  std::string out;
  std::string shard;
  std::uint32_t trace = 0;
  bool quiet = false;
  std::string bus;
  std::uint32_t domain_base = 100;
  std::string security;
  double startup_timeout_s = 60.0;
  std::string peers;
  std::string discovery_server;
  std::string junit;
  std::optional<std::uint32_t> shard_count;
};

int run_command(const RunArgs& a, const RunFunctionFactory& bus, const AfterBatch& after_batch) {
  return run_reporting_errors([&] {
    Scenario s = load_scenario_file(a.scenario);
    if (a.runs) s.runs = *a.runs;
    if (a.seed) s.master_seed = *a.seed;
    BatchOptions o;
    o.jobs = a.jobs;
    if (a.shard == "auto") {
      std::tie(o.shard_index, o.shard_count) = shard_from_environment(process_environment(), a.shard_count);
    } else if (!a.shard.empty()) {
      std::tie(o.shard_index, o.shard_count) = parse_shard(a.shard);
    }
    if (a.shard_count && a.shard != "auto") throw BatchError("--shard-count goes with --shard auto");
    if (o.shard_count > 1 && !a.junit.empty()) {
      throw BatchError("--junit: a shard is judged after plume merge; pass --junit to plume merge");
    }
    o.out_dir = a.out.empty() ? fs::path("results") / (s.name + "-" + utc_stamp()) : fs::path(a.out);
    o.trace_runs = a.trace;
    o.progress = a.quiet ? Progress::Style::kOff : Progress::Style::kAuto;
    o.folder_lock = std::make_shared<FolderLock>(o.out_dir, "plume run");  // held for the report too
    const BatchResult r = run_batch(s, o, bus(BusRunSetup{o.out_dir, a.domain_base, a.security, a.startup_timeout_s, a.peers,
                                                     a.discovery_server}));
    if (r.runs_resumed) {
      std::printf("resumed %u completed runs, ran %u\n", r.runs_resumed, r.runs_executed);
    }
    print_summary(o.out_dir, r);
    if (after_batch) after_batch(o.out_dir);
    if (o.shard_count > 1) {
      if (!s.expect.empty()) std::printf("expectations: judged after plume merge (this folder holds one shard)\n");
      return 0;
    }
    return judge_expectations(s, o.out_dir, a.junit);
  });
}

int validate_command(const std::vector<std::string>& files) {
  int status = 0;
  for (const std::string& f : files) {
    try {
      const Scenario s = load_scenario_file(f);
      std::printf("%s: ok (scenario \"%s\", %zu vehicle%s, %u runs)\n", f.c_str(), s.name.c_str(),
                  s.vehicles.size(), s.vehicles.size() == 1 ? "" : "s", s.runs);
    } catch (const ScenarioError& e) {
      for (const auto& m : e.messages()) std::fprintf(stderr, "error: %s\n", m.c_str());
      status = kExitUsage;
    }
  }
  return status;
}

int merge_command(const std::vector<std::string>& dirs, const std::string& out, const std::string& junit,
                  const AfterBatch& after_batch) {
  return run_reporting_errors([&] {
    std::vector<fs::path> paths(dirs.begin(), dirs.end());
    fs::path out_dir = out;
    if (out_dir.empty()) {
      const Scenario s = load_scenario_file(paths.front() / "scenario.json");
      out_dir = fs::path("results") / (s.name + "-merged-" + utc_stamp());
    }
    const BatchResult r = merge_shards(paths, out_dir, std::make_shared<FolderLock>(out_dir, "plume merge"));
    std::printf("merged %zu shards, %u runs\n", paths.size(), r.runs_resumed);
    print_summary(out_dir, r);
    if (after_batch) after_batch(out_dir);
    return judge_expectations(load_scenario_file(out_dir / results_files::kScenario), out_dir, junit);
  });
}

}  // namespace

void register_subcommands(BusChoices buses, AfterBatch after_batch) {
  cli::register_subcommand("run", [buses, after_batch](CLI::App& app) -> std::function<int()> {
    auto args = std::make_shared<RunArgs>();
    CLI::App* sub = app.add_subcommand("run", "Run a scenario's Monte-Carlo batch and score it (Table I)");
    sub->add_option("scenario", args->scenario, "Scenario file (JSON, scenarios/scenario.schema.json)")
        ->required();
    sub->add_option("--runs", args->runs, "Number of runs (overrides the scenario's)")->check(CLI::Range(1u, 10000000u));
    sub->add_option("--seed", args->seed, "Master seed (overrides the scenario's), 0 to 2^63-1")
        ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{9223372036854775807ULL}));
    sub->add_option("--jobs,-j", args->jobs, "Worker threads (default: all hardware threads)")
        ->check(CLI::Range(1u, 1024u));
    sub->add_option("--out,-o", args->out, "Results folder (default results/<scenario>-<UTC time>/); "
                                           "an existing folder is resumed");
    sub->add_option("--shard", args->shard,
                    "Run only shard I of N (I/N, 0 <= I < N): runs i with i % N == I; \"auto\": I/N from a Slurm "
                    "job array or a Kubernetes Indexed Job (docs/cluster.md)");
    sub->add_option("--shard-count", args->shard_count,
                    "With --shard auto in a Kubernetes Indexed Job: the number of shards (the Job's completions)")
        ->check(CLI::Range(1u, 1000000u));
    sub->add_option("--trace", args->trace, "Write trajectories (CSV) of the first K runs");
    sub->add_flag("--quiet,-q", args->quiet, "No progress on stderr");
    sub->add_option("--domain-base", args->domain_base,
                    "With --bus dds: runs claim free DDS domains from this one up (100 of them, at most 232), "
                    "host-wide; give each host of a multi-host set-up its own base")
        ->check(CLI::Range(0u, 232u));
    std::vector<std::string> names;
    for (const auto& b : buses) names.push_back(b.first);
    args->bus = names.front();
    sub->add_option("--bus", args->bus,
                    "Where each run's components live: " + CLI::detail::join(names, ", ") + " (default " +
                        names.front() + ")")
        ->check(CLI::IsMember(names));
    sub->add_option("--security", args->security,
                    "DDS Security credentials folder (from plume keys); with --bus dds");
    sub->add_option("--startup-timeout", args->startup_timeout_s,
                    "With --bus dds: seconds each run waits for its components, external vehicles included, "
                    "before it fails naming the missing ones")
        ->check(duration_option_range());
    sub->add_option("--peers", args->peers,
                    "With --bus dds: hosts (comma-separated) every component announces itself to by unicast besides "
                    "localhost, for peers on other hosts; the run goes over UDP");
    sub->add_option("--discovery-server", args->discovery_server,
                    "With --bus dds: HOST:PORT of a Fast DDS Discovery Server every component discovers through; "
                    "the run goes over UDP");
    sub->add_option("--junit", args->junit,
                    "Write the verdicts of the scenario's expectations as JUnit XML to this file "
                    "(exit status 4 when one fails)");
    return [args, buses, after_batch] {
      for (const auto& b : buses)
        if (b.first == args->bus) return run_command(*args, b.second, after_batch);
      return 2;
    };
  });
  cli::register_subcommand("validate", [](CLI::App& app) -> std::function<int()> {
    auto files = std::make_shared<std::vector<std::string>>();
    CLI::App* sub = app.add_subcommand("validate", "Check scenario files without running them");
    sub->add_option("files", *files, "Scenario files")->required();
    return [files] { return validate_command(*files); };
  });
  cli::register_subcommand("merge", [after_batch](CLI::App& app) -> std::function<int()> {
    auto dirs = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    auto junit = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand("merge", "Join the results folders of a sharded batch");
    sub->add_option("dirs", *dirs, "Shard folders (from plume run --shard I/N)")->required();
    sub->add_option("--out,-o", *out, "Merged folder (default results/<scenario>-merged-<UTC time>/)");
    sub->add_option("--junit", *junit, "Write the verdicts of the scenario's expectations as JUnit XML to this file");
    return [dirs, out, junit, after_batch] { return merge_command(*dirs, *out, *junit, after_batch); };
  });
}

}  // namespace plume::scenarios
