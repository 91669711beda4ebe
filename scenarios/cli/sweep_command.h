#pragma once
// `plume sweep SCENARIO --set POINTER=v1,v2,… [--set …] --out DIR`: one
// ordinary results folder per grid point (resumable, shardable by hand,
// locked like plume run's), then sweep.json, sweep.md and the sweep page.

#include "scenarios/cli/scenario_commands.h"

namespace plume::scenarios {

// `after_point(dir)` runs once per finished point folder (the host writes its
// report), `after_sweep(dir)` once the sweep folder's files are written (the
// host writes the sweep page).
void register_sweep_subcommand(BusChoices buses, AfterBatch after_point, AfterBatch after_sweep);

}  // namespace plume::scenarios
