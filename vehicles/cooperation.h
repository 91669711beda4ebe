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
  // Coordinated search, taking turns at a contested cloverleaf
  // (cloverleaf_turns.h): a vehicle about to fly a cloverleaf around an LCDP
  // near which a neighbour ranked before it (a smaller vehicle key) recorded
  // an LCDP in the last turn_claim_age_s, and near which some vehicle still
  // is, waits at a station instead, and flies its cloverleaf once the turn is
  // free.
  bool cloverleaf_turns = false;
  // ... only once a cooperative declaration was made (this vehicle's or a
  // neighbour's): before it the vehicles work the source together.
  bool turns_after_cooperative_declaration = false;
  double turn_zone_m = 20.0;        // a claim's LCDP within this of ours, a vehicle within this of the claim; bounds [1, 100]
  double turn_station_m = 30.0;     // the station across the flow from the LCDP; bounds [1, 100]
  double turn_claim_age_s = 120.0;  // a claim lapses this long after its LCDP; bounds [1, 1000]
  // At most this long waiting in all (then it flies its cloverleafs whatever
  // the claims), so the last-ranked vehicle is not kept out past T_max.
  double turn_wait_max_s = 1000.0;  // bounds [0, 10000]
};

}  // namespace plume::vehicles
