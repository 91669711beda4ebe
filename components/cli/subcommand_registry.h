#pragma once
// Subcommands of the `plume` host. The mechanism only: it knows no area.
// Each area registers its subcommands here; the host's main() only builds
// the command line and dispatches.

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace plume::cli {

// Adds one subcommand to `app`; returns the function that runs it once parsed.
// The function returns the process exit status.
using SubcommandFactory = std::function<std::function<int()>(CLI::App& app)>;

struct SubcommandEntry {
  std::string name;
  SubcommandFactory factory;
};

// The list of subcommands, in --help order. Filled by register_subcommand().
std::vector<SubcommandEntry>& subcommand_registry();

// Called from each area's registration function; the plume host
// (scenarios/app/main.cpp) calls those.
void register_subcommand(std::string name, SubcommandFactory factory);

}  // namespace plume::cli
