#pragma once
// What a vehicle of a swarm shares and how it cooperates (vehicles/README.md,
// "Swarm"): the cooperative declarator over the swarm's LCDPs, whether a
// cooperative declaration ends the search, and the coordinated search.
#include "vehicles/siz_f.h"

namespace plume::vehicles {

struct CooperationParams {
  // SIZ_F over the swarm's LCDPs ("swarm_siz_f"); off by default, so a
  // single vehicle is unchanged.
  SizFParams siz_f{false, 6.0, 6};
  // A cooperative declaration — this vehicle's or one a neighbour published —
  // ends this vehicle's search: it returns home without waiting for its own
  // declarators.
  bool declaration_ends_search = false;
  // Coordinated search: a cloverleaf's first leaf goes to the side of its
  // LCDP away from the nearest neighbour within avoidance.engage_distance_m
  // (instead of away from the vehicle itself), so vehicles meeting at one
  // LCDP split to both sides of the plume. Only with
  // reacquire_plume.alternate_sides off.
  bool cloverleaf_away_from_neighbours = false;
};

}  // namespace plume::vehicles
