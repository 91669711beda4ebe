// A study's own `plume`: the installed host with this study's additions made
// before the command line is parsed. Every subcommand (run, sweep, merge,
// report, and world / vehicle / score for the processes of `--bus dds`) is
// plume's own, so its batches, DDS runs and reports are those of plume.
#include <cstdio>
#include <cstring>

#include "plume_version.h"
#include "scenarios/app/host.h"

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--study-version") == 0) {
    std::printf("my_plume study host on plume-swarm %s\n", PLUME_VERSION_STRING);
    return 0;
  }
  return plume::app::run_host(argc, argv);
}
