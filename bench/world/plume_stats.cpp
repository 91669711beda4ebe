// Plume statistics of the world core at the paper profile, for comparison
// with pompy (scripts/pompy_compare.py) and the tables of world/README.md:
//   build/bin/plume_stats --dispersion 3d --seeds 1,2,3 --horizon-s 600
// Prints one JSON object per seed on stdout.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "world/plume_statistics.h"

int main(int argc, char** argv) {
  CLI::App app{"Centreline intermittency, encounters and mean width of the plume (world core, paper profile)"};
  std::string dispersion = "3d";
  std::vector<std::uint64_t> seeds{1};
  plume::world::PlumeStatisticsOptions options;
  app.add_option("--dispersion", dispersion, "3d or 2d filament dispersion")->check(CLI::IsMember({"3d", "2d"}));
  app.add_option("--seeds", seeds, "plume seeds, comma separated")->delimiter(',');
  app.add_option("--spin-up-s", options.spin_up_s, "plume time before measuring, s")->check(CLI::Range(0.0, 1e5));
  app.add_option("--horizon-s", options.horizon_s, "measured plume time, s")->check(CLI::Range(0.01, 1e6));
  app.add_option("--downstream-m", options.downstream_m, "probe distances from the source along the mean flow, m")
      ->delimiter(',');
  CLI11_PARSE(app, argc, argv);

  plume::world::PlumeParams params;
  params.filaments.dispersion =
      dispersion == "2d" ? plume::world::FilamentDispersion::k2d : plume::world::FilamentDispersion::k3d;
  try {
    for (const std::uint64_t seed : seeds) {
      const plume::world::PlumeStatistics s = plume::world::measure_plume_statistics(params, seed, options);
      nlohmann::json probes = nlohmann::json::array();
      for (const auto& p : s.probes) {
        probes.push_back({{"downstream_m", p.downstream_m},
                          {"intermittency", p.intermittency},
                          {"encounters", p.encounters},
                          {"encounters_per_min", p.encounters_per_min},
                          {"centroid_m", p.centroid_m},
                          {"width_m", p.width_m}});
      }
      std::cout << nlohmann::json{{"model", "plume-swarm"},
                                  {"dispersion", dispersion},
                                  {"seed", seed},
                                  {"spin_up_s", options.spin_up_s},
                                  {"horizon_s", options.horizon_s},
                                  {"mean_filaments", s.mean_filaments},
                                  {"probes", probes}}
                       .dump()
                << std::endl;
    }
  } catch (const std::exception& e) {
    std::cerr << "plume_stats: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
