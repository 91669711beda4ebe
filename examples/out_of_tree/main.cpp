// A study's own `plume`: the installed host with this study's additions —
// the upflow_centroid declarator and the lawnmower Find-Plume layer —
// registered before the command line is parsed. Every subcommand (run,
// sweep, merge, report, and world / vehicle / score for the processes of
// `--bus dds`, which are this same executable) is plume's own, so its
// batches, DDS runs and reports are those of plume, with these parts in.
#include <cstdio>
#include <cstring>

#include "lawnmower.h"
#include "plume_version.h"
#include "scenarios/app/host.h"
#include "scenarios/behavior_registry.h"
#include "scenarios/declarator_registry.h"
#include "upflow_centroid.h"

namespace {

using nlohmann::json;

void register_study_parts() {
  plume::scenarios::declarator_registry().add({
      "upflow_centroid",
      json::parse(R"({
        "type": "object", "additionalProperties": false,
        "properties": {
          "radius_m": {"description": "zone radius around the most up-flow LCDP, m", "type": "number",
                       "exclusiveMinimum": 0, "maximum": 100, "default": 6.0},
          "n_min": {"description": "declare when more LCDPs than this are in the zone", "type": "integer",
                    "minimum": 0, "maximum": 1000, "default": 6},
          "length_m": {"description": "e-folding distance of the weights behind the most up-flow LCDP, m",
                       "type": "number", "exclusiveMinimum": 0, "maximum": 1000, "default": 2.0}}})"),
      nullptr,
      [](const json& p) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "r = %g m, N_min = %d, λ = %g m", p.at("radius_m").get<double>(),
                      p.at("n_min").get<int>(), p.at("length_m").get<double>());
        return std::string(buf);
      },
      [](const json& p) {
        return std::make_unique<study::UpflowCentroid>(study::UpflowCentroidParams{
            p.at("radius_m").get<double>(), p.at("n_min").get<int>(), p.at("length_m").get<double>()});
      }});

  plume::scenarios::find_plume_registry().add({
      "lawnmower",
      json::parse(R"({
        "type": "object", "additionalProperties": false,
        "properties": {
          "speed_mps": {"type": "number", "minimum": 0.25, "maximum": 2.0, "default": 2.0},
          "lane_spacing_m": {"type": "number", "exclusiveMinimum": 0, "maximum": 100, "default": 10.0},
          "boundary_margin_m": {"type": "number", "minimum": 0, "maximum": 50, "default": 8.0},
          "lookahead_m": {"type": "number", "minimum": 0, "maximum": 100, "default": 10.0}}})"),
      nullptr,
      nullptr,
      [](const json& p) {
        return std::make_unique<study::Lawnmower>(study::LawnmowerParams{
            p.at("speed_mps").get<double>(), p.at("lane_spacing_m").get<double>(),
            p.at("boundary_margin_m").get<double>(), p.at("lookahead_m").get<double>()});
      }});
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--study-version") == 0) {
    std::printf("my_plume study host on plume-swarm %s\n", PLUME_VERSION_STRING);
    return 0;
  }
  register_study_parts();
  return plume::app::run_host(argc, argv);
}
