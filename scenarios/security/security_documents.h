#pragma once
// The DDS Security documents of a run (OMG DDS Security 1.1, §9.4): the
// governance (what every participant of the domain must do) and one
// permissions document per role (what that identity may publish). Pure text
// generation; key_maker.h signs and writes them.
//
// Roles and what they may publish:
//   world     RunInfo, SensorReading, RunStatus, PlumeSnapshot, clock
//   vehicle   VehicleAnnounce, VehicleState, LcdpEvent, SourceDeclaration
//   observer  VehicleAnnounce (its "observer" announce) only
// A role publishes only in the DDS partition named after it ("world", the
// vehicle id, the observer name), so a vehicle's credentials cannot open a
// writer that claims another vehicle's partition (components/dds/README.md);
// the world also in the vehicles' key partitions "plume/key/<id>"
// (components/dds/key_partition.h), where its per-vehicle SensorReading
// writers publish. Every role may subscribe to every topic in any
// partition, except that a vehicle may read SensorReading only in its own
// key partition: its credentials cannot read another vehicle's readings.

#include <cstdint>
#include <string>
#include <vector>

namespace plume::scenarios::security {

enum class RoleKind { kWorld, kVehicle, kObserver };

struct Role {
  std::string name;  // "world", a vehicle id, an observer name ("scorer"); the certificate's CN
  RoleKind kind = RoleKind::kVehicle;
};

// The certificate subject of a role, as it appears in the permissions document.
std::string subject_name(const Role& role);

struct GovernanceOptions {
  // Payloads AES-GCM encrypted (true) or only GMAC-signed (false); either
  // way discovery and liveliness are encrypted and every participant must
  // authenticate.
  bool encrypt_payload = true;
};

std::string governance_xml(const GovernanceOptions& options);

// not_before / not_after: "YYYY-MM-DDThh:mm:ss" (UTC), the certificate's window.
std::string permissions_xml(const Role& role, const std::string& not_before, const std::string& not_after);

// The wire topic names a role kind may publish (logical and "rt/" ROS 2 names).
std::vector<std::string> published_topics(RoleKind kind);

}  // namespace plume::scenarios::security
