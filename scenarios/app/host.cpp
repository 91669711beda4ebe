// The `plume` host: the composition root. It sits above every area and is
// the one place that knows them all; each area registers its own
// subcommands (components/cli/subcommand_registry.h) and run_host() only
// builds the command line and dispatches. Registration order is --help order.

#include "scenarios/app/host.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <functional>
#include <map>

#include "components/cli/subcommand_registry.h"
#include "plume_version.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/bus_run/process_commands.h"
#include "scenarios/bus_run/process_batch.h"
#include "scenarios/cli/scenario_commands.h"
#include "scenarios/cli/sweep_command.h"
#include "scenarios/report/report.h"
#include "scenarios/agent_assembly.h"
#include "scenarios/batch_error.h"
#include "scenarios/results_files.h"
#include "scenarios/security/keys_command.h"

namespace {

namespace ps = plume::scenarios;

// `plume run --bus inprocess` (default): every run's components on an
// in-process bus; `--bus dds`: every component in its own process over
// Fast DDS, one domain per concurrent run.
ps::BusChoices bus_choices() {
  return {
      {"inprocess",
       [](const ps::BusRunSetup& setup) {
         if (!setup.security_dir.empty()) {
           throw ps::BatchError("--security applies to --bus dds: the in-process bus has no network to secure");
         }
         return ps::RunFunction(ps::run_single_inprocess);
       }},
      {"dds", ps::process_run_function},
  };
}

// A batch or a merge ends with its HTML report.
void write_report(const std::filesystem::path& dir) {
  ps::report::write_report(dir);
  std::printf("report: %s\n", (dir / ps::results_files::kReport).c_str());
}

}  // namespace

namespace plume::app {

int run_host(int argc, char** argv) {
  CLI::App app{"plume-swarm: multi-vehicle chemical plume tracing studies over DDS"};
  app.set_version_flag("--version", std::string("plume ") + PLUME_VERSION_STRING);
  app.require_subcommand(0, 1);

  ps::seal_registries();  // a host's declarators and behaviors are registered by now
  ps::register_subcommands(bus_choices(), write_report);  // run, validate, merge (scenarios)
  ps::register_sweep_subcommand(bus_choices(), write_report, [](const std::filesystem::path& dir) {
    ps::report::write_sweep_report(dir);
    std::printf("report: %s\n", (dir / ps::results_files::kSweepReport).c_str());
  });  // sweep (scenarios)
  ps::report::register_subcommands();                     // report (scenarios/report)
  ps::register_world_subcommand();                        // world: the world service alone
  ps::register_vehicle_subcommand();                      // vehicle: one vehicle component alone
  ps::register_score_subcommand();                        // score: the run recorder alone
  ps::security::register_keys_subcommand();               // keys: DDS Security credentials for a scenario

  std::map<std::string, std::function<int()>> runners;
  for (auto& entry : plume::cli::subcommand_registry()) {
    runners[entry.name] = entry.factory(app);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 uses exit code 0 for --help/--version; usage errors become 2.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  for (auto* sub : app.get_subcommands()) {
    auto it = runners.find(sub->get_name());
    if (it != runners.end()) return it->second();
  }
  std::fputs(app.help().c_str(), stdout);
  return 0;
}

}  // namespace plume::app
