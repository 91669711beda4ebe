// The `plume` command (scenarios/app/host.h does the work, so a user's own
// host linking the installed libraries runs the same subcommands).
#include "scenarios/app/host.h"

int main(int argc, char** argv) { return plume::app::run_host(argc, argv); }
