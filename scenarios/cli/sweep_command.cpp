#include "scenarios/cli/sweep_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/cli/subcommand_registry.h"
#include "scenarios/batch_error.h"
#include "scenarios/cli/command_errors.h"
#include "scenarios/durable_write.h"
#include "scenarios/folder_lock.h"
#include "scenarios/results_files.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/sweep_grid.h"
#include "scenarios/sweep_results.h"
#include "world/random.h"

namespace plume::scenarios {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// More points than this is a typo (a sweep of 10⁴ batches would run for days).
constexpr std::size_t kMaxSweepPoints = 1000;

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::optional<std::uint32_t> runs;
  std::optional<std::uint64_t> seed;
  bool independent_seeds = false;
  unsigned jobs = 0;
  std::string out;
  bool quiet = false;
  std::string bus;
};


// Every point's scenario, each validated before anything runs; all problems at once.
std::vector<Scenario> point_scenarios(const SweepArgs& a, const Scenario& base,
                                      const std::vector<SweepParameter>& parameters,
                                      const std::vector<SweepPoint>& grid) {
  const json resolved = scenario_to_json(base);
  std::vector<Scenario> out;
  std::vector<std::string> errors;
  for (const SweepPoint& point : grid) {
    const std::string where = a.scenario + " (sweep point " + point.folder + ": " + point.label + ")";
    try {
      Scenario s = scenario_from_json(apply_sweep_point(resolved, parameters, point), where);
      s.master_seed = a.independent_seeds ? world::derive_seed(base.master_seed, point.index) & 0x7fffffffffffffffULL
                                          : base.master_seed;
      out.push_back(std::move(s));
    } catch (const ScenarioError& e) {
      errors.insert(errors.end(), e.messages().begin(), e.messages().end());
    } catch (const std::invalid_argument& e) {
      errors.push_back(where + ": " + e.what());
    }
  }
  if (!errors.empty()) throw ScenarioError(errors);
  return out;
}

int sweep_command(const SweepArgs& a, const RunFunctionFactory& bus, const AfterBatch& after_point,
                  const AfterBatch& after_sweep) {
  return run_reporting_errors([&] {
    Scenario base = load_scenario_file(a.scenario);
    if (a.runs) base.runs = *a.runs;
    if (a.seed) base.master_seed = *a.seed;
    std::vector<SweepParameter> parameters;
    try {
      for (const std::string& text : a.sets) parameters.push_back(parse_sweep_parameter(text));
    } catch (const std::invalid_argument& e) {
      throw BatchError(e.what());
    }
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      for (std::size_t k = 0; k < i; ++k) {
        if (parameters[k].pointer == parameters[i].pointer) {
          throw BatchError("--set " + parameters[i].pointer + " given twice; list all its values in one --set");
        }
      }
    }
    const std::vector<SweepPoint> grid = sweep_grid(parameters);
    if (grid.size() > kMaxSweepPoints) {
      throw BatchError("--set: the grid has " + std::to_string(grid.size()) + " points, more than " +
                       std::to_string(kMaxSweepPoints));
    }
    const std::vector<Scenario> scenarios = point_scenarios(a, base, parameters, grid);

    const fs::path dir = a.out;
    FolderLock lock(dir, "plume sweep");
    const json plan = sweep_plan_json(scenario_digest(base), parameters, base.runs, base.master_seed,
                                      !a.independent_seeds);
    const fs::path sweep_path = dir / results_files::kSweep;
    if (fs::exists(sweep_path)) {
      const json earlier = read_json_file(sweep_path);
      if (earlier.value("plan", json()) != plan) {
        throw BatchError(dir.string() + " holds another sweep (" + sweep_path.string() +
                         ": other scenario, parameters, runs or seed); choose another --out");
      }
    } else if (fs::exists(dir / results_files::kSweepPoints)) {
      throw BatchError(dir.string() + " has points/ but no " + results_files::kSweep + "; choose another --out");
    }
    // The plan first, so a killed sweep is resumed only by the same sweep.
    write_text_file_atomically(sweep_path, sweep_file_json(base.name, plan, {}).dump(2) + "\n");

    std::vector<SweepPointResult> results;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const fs::path point_dir = dir / results_files::kSweepPoints / grid[i].folder;
      std::printf("point %zu/%zu: %s\n", i + 1, grid.size(), grid[i].label.c_str());
      std::fflush(stdout);
      BatchOptions o;
      o.jobs = a.jobs;
      o.out_dir = point_dir;
      o.progress = a.quiet ? Progress::Style::kOff : Progress::Style::kAuto;
      o.folder_lock = std::make_shared<FolderLock>(point_dir, "plume sweep");
      BusRunSetup setup;  // a sweep's points run with the bus defaults (no security, local discovery)
      setup.results_dir = point_dir;
      const RunFunction point_run = bus(setup);
      const BatchResult r = run_batch(scenarios[i], o, point_run);
      if (r.runs_resumed) std::printf("  resumed %u completed runs, ran %u\n", r.runs_resumed, r.runs_executed);
      if (after_point) after_point(point_dir);
      results.push_back({grid[i], scenarios[i].master_seed, read_json_file(point_dir / results_files::kSummary)});
    }
    const json sweep = sweep_file_json(base.name, plan, results);
    write_text_file_atomically(sweep_path, sweep.dump(2) + "\n");
    write_text_file_atomically(dir / results_files::kSweepTable, sweep_markdown(sweep));
    std::printf("sweep: %s (%zu points)\n", dir.string().c_str(), grid.size());
    if (after_sweep) after_sweep(dir);
    return 0;
  });
}

}  // namespace

void register_sweep_subcommand(BusChoices buses, AfterBatch after_point, AfterBatch after_sweep) {
  cli::register_subcommand("sweep", [buses, after_point, after_sweep](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<SweepArgs>();
    CLI::App* sub = app.add_subcommand("sweep", "Run a scenario over a grid of parameter values (one batch per point)");
    sub->add_option("scenario", a->scenario, "Scenario file (JSON)")->required();
    sub->add_option("--set", a->sets,
                    "POINTER=v1,v2,...: a JSON pointer into the scenario (defaults filled in), e.g. "
                    "/vehicles/0/siz_f/epsilon_m=4,6,8; repeat for a grid")
        ->required();
    sub->add_option("--runs", a->runs, "Runs per point (overrides the scenario's)")->check(CLI::Range(1u, 10000000u));
    sub->add_option("--seed", a->seed, "Master seed (overrides the scenario's), 0 to 2^63-1")
        ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{9223372036854775807ULL}));
    sub->add_flag("--independent-seeds", a->independent_seeds,
                  "Give each point its own master seed (derived from the master seed and the point's index) "
                  "instead of the same one (common random numbers)");
    sub->add_option("--jobs,-j", a->jobs, "Worker threads (default: all hardware threads)")->check(CLI::Range(1u, 1024u));
    sub->add_option("--out,-o", a->out, "Sweep folder (an existing one of the same sweep is resumed)")->required();
    sub->add_flag("--quiet,-q", a->quiet, "No progress on stderr");
    std::vector<std::string> names;
    for (const auto& b : buses) names.push_back(b.first);
    a->bus = names.front();
    sub->add_option("--bus", a->bus, "Where each run's components live: " + CLI::detail::join(names, ", "))
        ->check(CLI::IsMember(names));
    return [a, buses, after_point, after_sweep] {
      for (const auto& b : buses)
        if (b.first == a->bus) return sweep_command(*a, b.second, after_point, after_sweep);
      return kExitUsage;
    };
  });
}

}  // namespace plume::scenarios
