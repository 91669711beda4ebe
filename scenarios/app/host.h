#pragma once
// The `plume` host as a library call: registers every area's subcommands
// (run, validate, merge, sweep, report, world, vehicle, score, keys), parses
// the command line and runs the chosen one; returns the exit status.
// `plume`'s main() is this call alone; a user's host (find_package(plume_swarm),
// target plume_swarm::host) makes its own additions first and then calls it,
// so its batches, DDS processes and reports are plume's own.

namespace plume::app {

int run_host(int argc, char** argv);

}  // namespace plume::app
