#pragma once
// What a vehicle of a swarm shares and how it cooperates (vehicles/README.md,
// "Swarm"): whether a cooperative declaration ends the search, and the
// coordinated search. The cooperative declarator itself (swarm_siz_f.h) is
// named in the vehicle's declarators like SIZ_T and SIZ_F.

namespace plume::vehicles {

struct CooperationParams {
  // Both off by default (and then not written to a scenario's canonical
  // JSON, so its digest is that of a scenario without them).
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
