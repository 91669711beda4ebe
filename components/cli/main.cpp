// The `plume` command: one host for every subcommand (run, validate, world,
// vehicle, score, merge, report). Subcommands live beside the code they drive.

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
#include "scenarios/report/report.h"
#include "scenarios/results_files.h"

int main(int argc, char** argv) {
  CLI::App app{"plume-swarm: multi-vehicle chemical plume tracing studies over DDS"};
  app.set_version_flag("--version", std::string("plume ") + PLUME_VERSION_STRING);
  app.require_subcommand(0, 1);

  // `plume run --bus inprocess` (default): every run's components on an
  // in-process bus; `--bus dds`: every component in its own process over
  // Fast DDS, one domain per concurrent run.
  namespace ps = plume::scenarios;
  ps::register_subcommands({
      {"inprocess", [](const ps::BusRunSetup&) { return ps::RunFunction(ps::run_single_inprocess); }},
      {"dds", ps::process_run_function},
  }, [](const std::filesystem::path& dir) {
    plume::scenarios::report::write_report(dir);
    std::printf("report: %s\n", (dir / ps::results_files::kReport).c_str());
  });
  plume::scenarios::report::register_subcommands();
  plume::scenarios::register_process_subcommands();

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
