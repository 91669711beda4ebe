#pragma once
// The world's relay of what vehicles share (README "Swarm"): every LcdpEvent
// and SourceDeclaration a vehicle publishes reaches every other vehicle with
// the next SensorReading, at one defined period boundary on every bus.
//
// A native vehicle publishes the events of round k before its VehicleState k,
// which counts them (lcdps_published, declarations_published). On DDS the
// events travel on their own topics and may arrive after the state, so the
// world closes round k only when it holds every event the states count
// (complete()); then forward() hands SensorReading k+1 all events not yet
// forwarded, by vehicle id, then in publication order. The same events reach
// every vehicle at the same round whatever the arrival order. A vehicle that
// publishes events but never counts them (a foreign one) is relayed as its
// events arrive.
//
// Pure bookkeeping over the wire types; the checks of each sample are the
// caller's (sample_checks.h). No allocation once the vectors have grown.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/SourceDeclaration.h"

namespace plume::world {

class SwarmRelay {
 public:
  // SensorReading.idl: sequence<LcdpEvent, 256> swarm_lcdps, sequence<SourceDeclaration, 256> swarm_declarations.
  static constexpr std::size_t kMaxPerReading = 256;

  // An event of a vehicle the caller has admitted. Returns a reason to
  // reject the vehicle: an LCDP index out of order (indices count 0, 1, 2, ...;
  // a repeat of one already held is ignored).
  std::optional<std::string> on_lcdp(const std::string& id, const plume_msgs::msg::LcdpEvent& e);
  void on_declaration(const std::string& id, const plume_msgs::msg::SourceDeclaration& d);
  // The counts of the vehicle's first answer to a round. Returns a reason to
  // reject the vehicle: a count below one it gave before.
  std::optional<std::string> on_counts(const std::string& id, std::uint32_t lcdps, std::uint32_t declarations);

  // Every event the vehicle has counted has arrived.
  bool complete(const std::string& id) const;
  // Why not, for the rejection: "counted 3 LcdpEvents, 2 arrived".
  std::string missing(const std::string& id) const;
  // A vehicle that left the run (lost, rejected): its events go no further.
  void forget(const std::string& id);

  // The events not forwarded yet, by vehicle id then publication order, at
  // most kMaxPerReading of each kind (the rest go with the next reading);
  // marks them forwarded.
  void forward(std::vector<plume_msgs::msg::LcdpEvent>& lcdps,
               std::vector<plume_msgs::msg::SourceDeclaration>& declarations);

 private:
  struct Shared {
    std::vector<plume_msgs::msg::LcdpEvent> lcdps;
    std::vector<plume_msgs::msg::SourceDeclaration> declarations;
    std::uint32_t lcdps_counted = 0, declarations_counted = 0;
    std::size_t lcdps_forwarded = 0, declarations_forwarded = 0;
    bool gone = false;
  };
  std::map<std::string, Shared> vehicles_;  // by id: forwarding order never depends on arrival
};

}  // namespace plume::world
