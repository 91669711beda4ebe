#pragma once
// Encounter memory of the avoidance layer: for each neighbour that became a
// threat, the side of the pass both vehicles agreed on, kept until the
// encounter ends (vehicles/README.md, "Avoidance").
//
// The side is the sense s = ±1 in which the line of sight to the neighbour
// turns, sign(d × w) with d = q − p and w = v_q − v_p: the pair's d and w
// are exact opposites, so both vehicles read the same s from the same poses,
// and it is a property of the encounter, not of either vehicle's heading or
// velocity, so it stays the same physical side while they turn. Neighbours
// come without ids: the memory follows each neighbour through the match the
// velocity estimate makes (the previous period's neighbour nearest to it).
// Fixed storage, no allocation; a new agent (a new run) starts empty.
#include <array>
#include <cstdint>

namespace plume::vehicles {

class EncounterMemory {
 public:
  static constexpr int kCapacity = 32;

  // A new period with count neighbours (truncated to kCapacity); none is
  // remembered until inherit() carries its side over.
  void next_period(int count);
  // Neighbour i is the one the previous period listed as `match` (−1: none):
  // it keeps that encounter's side.
  void inherit(int i, int match);
  // The side agreed for neighbour i: +1 / −1, or 0 when it is no encounter.
  int side(int i) const { return i < count_ ? sides_[i] : 0; }
  void keep(int i, int side);
  void forget(int i) { keep(i, 0); }
  // No neighbours this period (none given, or avoidance not run).
  void clear() { next_period(0); }

 private:
  std::array<std::int8_t, kCapacity> sides_{};
  std::array<std::int8_t, kCapacity> previous_{};
  int count_ = 0;
  int previous_count_ = 0;
};

}  // namespace plume::vehicles
