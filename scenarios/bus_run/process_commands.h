#pragma once
// The components of one run as separate processes over Fast DDS:
//   plume world   SCENARIO.json [--run I] [--domain D] ...   the world service (clock master)
//   plume vehicle SCENARIO.json --id ID [--run I] ...       one vehicle agent
//   plume score   SCENARIO.json [--run I] [--result FILE]   the run recorder; writes the RunResult
// Started by hand (any order, one host or several) or by `plume run --bus dds`.
// A process whose peers fall silent exits with status 3 and says so.

namespace plume::scenarios {

// Each adds one subcommand to the plume host (scenarios/app).
void register_world_subcommand();
void register_vehicle_subcommand();
void register_score_subcommand();

}  // namespace plume::scenarios
