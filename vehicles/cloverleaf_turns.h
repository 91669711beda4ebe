#pragma once
// Coordinated search: taking turns at a contested cloverleaf
// (cooperation.cloverleaf_turns; vehicles/README.md, "Swarm").
//
// Beside neighbours a vehicle's own run of consecutive LCDPs near the source
// — SIZ_T's evidence — is broken by other vehicles working the same place:
// on 100 runs of swarm3_coop_own, 91 % of the breaks (an LCDP more than ε
// from the one before) near the source of the vehicles whose SIZ_T failed
// came with another vehicle within 10 m or one recording an LCDP within 10 m
// of the same LCDP (README "Swarm", "Coordinated search"). So only one
// vehicle flies a cloverleaf at a place at a time; the others wait clear of
// it, out of avoidance's reach, and take their turn after it.
//
// Roles come from what every vehicle already shares — the relayed LCDPs
// with their vehicle keys, and the neighbours' positions — so the vehicles
// agree without a negotiator. A neighbour ranked before this vehicle (a
// smaller vehicle key) claims the place of this vehicle's LCDP c when
//   its latest LCDP q lies within turn_zone_m of c,
//   q is at most turn_claim_age_s old, and
//   some other vehicle is still within turn_zone_m of q (the claimant has
//   not gone home; neighbours carry no ids, so any vehicle counts).
// The vehicle with the smallest key among those at a place never waits, so
// there is always one working it, and no two wait for each other.
//
// While claimed the vehicle circles a station turn_station_m across the
// flow from c on its own side (a second claim: as far again down-flow, so
// two waiting vehicles keep apart), kept inside the area; once no claim is
// left it flies its cloverleaf around the most recent of its own LCDP and
// the claims it waited on — the freshest evidence of where the plume is.
// State: each neighbour's latest LCDP, in fixed storage; a new agent (a new
// run) starts empty.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "vehicles/cooperation.h"
#include "vehicles/types.h"

namespace plume::vehicles {

class CloverleafTurns {
 public:
  static constexpr int kCapacity = 32;  // neighbours remembered; more are ignored
  static constexpr double kOrbitRadiusM = 8.0;  // above the 6 m turning radius

  CloverleafTurns(const CooperationParams& params, std::uint32_t own_key) : params_(params), own_key_(own_key) {}

  // A neighbour's LCDP as relayed (vehicle_key set): kept if it is that
  // neighbour's latest.
  void observe(const Lcdp& lcdp);

  struct Claims {
    int count = 0;  // neighbours ranked before this vehicle claiming the place
    Lcdp latest;    // the most recent of their LCDPs (valid when count > 0)
  };
  // The claims on the place of LCDP c at time t_s, given the other vehicles'
  // positions this period.
  Claims claims_on(const Lcdp& c, double t_s, const Eigen::Vector2d* neighbours_m, int neighbour_count) const;

  // Where to wait for the turn at c from vehicle_m (see above).
  Eigen::Vector2d station_m(const Lcdp& c, const Eigen::Vector2d& vehicle_m, int claims,
                            const Eigen::AlignedBox2d& area_m) const;

  // Circling the station counter-clockwise at kOrbitRadiusM: the tangent,
  // plus the radial error as a fraction of the radius (inward from afar).
  static Command circle(const Eigen::Vector2d& vehicle_m, const Eigen::Vector2d& station_m, double speed_mps);

 private:
  struct Latest {
    std::uint32_t key = 0;
    Lcdp lcdp;
  };
  CooperationParams params_;
  std::uint32_t own_key_;
  std::array<Latest, kCapacity> latest_{};
  int count_ = 0;
};

}  // namespace plume::vehicles
