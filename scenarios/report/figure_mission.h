#pragma once
// The mission figure, after the paper's Fig. 5: the operation area with the
// plume at one moment (filaments shaded by concentration, the flow at the
// grid nodes), each vehicle's trajectory up to that moment coloured by its
// behavior mode, home, the LCDPs recorded so far, the SIZ_T / SIZ_F (and any
// other declarator's, the cooperative one of a swarm) declarations made so far, each
// vehicle's LCDPs ringed in its colour in a swarm, and the true source with the
// success radius around it.

#include <string>

#include "scenarios/report/mission_replay.h"

namespace plume::scenarios::report {

struct MissionPanel {
  std::string title;            // the SVG's <title>
  const PlumeSnapshot* plume;   // drawn as it is at plume->mission_t_s
  double until_t_s = 0.0;       // trajectory, LCDPs and declarations up to this mission time
};

std::string mission_figure_svg(const Mission& mission, const MissionPanel& panel);

// Arrow length per m/s of flow, metres per (m/s): 2 m/s draws 4 m, under the
// 5 m grid spacing of the paper's 21 x 21 grid.
inline constexpr double kFlowArrowScale_s = 2.0;

}  // namespace plume::scenarios::report
