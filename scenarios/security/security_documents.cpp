#include "scenarios/security/security_documents.h"

#include "components/dds/key_partition.h"
#include "components/topics.h"

namespace plume::scenarios::security {

namespace topics = components::topics;

namespace {

std::vector<std::string> with_ros2_names(std::vector<std::string> names) {
  const std::size_t n = names.size();
  for (std::size_t i = 0; i < n; ++i) names.push_back("rt/" + names[i]);
  return names;
}

std::string topic_list(const std::vector<std::string>& names, const char* indent) {
  std::string out;
  for (const auto& t : names) out += std::string(indent) + "<topic>" + t + "</topic>\n";
  return out;
}

}  // namespace

std::string subject_name(const Role& role) { return "CN=" + role.name + ",O=plume-swarm"; }

std::vector<std::string> published_topics(RoleKind kind) {
  switch (kind) {
    case RoleKind::kWorld:
      return with_ros2_names(
          {topics::kRunInfo.name, topics::kVehicleAssignment.name, topics::kSensorReading.name, topics::kRunStatus.name,
           topics::kPlumeSnapshot.name, topics::kClock.name});
    case RoleKind::kVehicle:
      return with_ros2_names(
          {topics::kVehicleAnnounce.name, topics::kVehicleState.name, topics::kLcdpEvent.name, topics::kSourceDeclaration.name});
    case RoleKind::kObserver:
      return with_ros2_names({topics::kVehicleAnnounce.name});
  }
  return {};
}

std::string governance_xml(const GovernanceOptions& o) {
  // Signed, not encrypted: the submessage (metadata) carries a GMAC over the
  // whole DATA submessage, serialized payload included, so every sample is
  // still authenticated; the payload itself is left plain. (Fast DDS 2.9.1's
  // payload-level SIGN fails to decode on the receiver: "Error decoding
  // encoded payload".)
  const char* metadata = o.encrypt_payload ? "ENCRYPT" : "SIGN";
  const char* data = o.encrypt_payload ? "ENCRYPT" : "NONE";
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- plume-swarm governance: every participant authenticates (PKI-DH), discovery
     and liveliness are encrypted, every topic is access-controlled. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range><min>0</min><max>232</max></id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>)") +
         metadata + R"(</metadata_protection_kind>
          <data_protection_kind>)" + data + R"(</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const Role& role, const std::string& not_before, const std::string& not_after) {
  std::string partitions = "            <partition>" + role.name + "</partition>\n";
  // The world's per-vehicle SensorReading writers publish in every vehicle's key partition too.
  if (role.kind == RoleKind::kWorld) {
    partitions += "            <partition>" + std::string(components::dds::kKeyPartitionPrefix) + "*</partition>\n";
  }
  // Fast DDS takes the first allow_rule that names a topic and checks every
  // partition of the endpoint against that rule's partitions only: so a
  // vehicle's SensorReading readers are held to its own key partition by a
  // rule of their own, ahead of the rule that lets it read everything else.
  std::string own_readings;
  if (role.kind == RoleKind::kVehicle) {
    own_readings = R"(      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <subscribe>
          <topics>
)" + topic_list(with_ros2_names({topics::kSensorReading.name}), "            ") +
                   R"(          </topics>
          <partitions>
            <partition>)" + components::dds::key_partition(role.name) + R"(</partition>
          </partitions>
        </subscribe>
      </allow_rule>
)";
  }
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" + role.name + R"(">
      <subject_name>)" + subject_name(role) + R"(</subject_name>
      <validity>
        <not_before>)" + not_before + R"(</not_before>
        <not_after>)" + not_after + R"(</not_after>
      </validity>
)" + own_readings + R"(      <allow_rule>
        <domains><id_range><min>0</min><max>232</max></id_range></domains>
        <publish>
          <topics>
)" + topic_list(published_topics(role.kind), "            ") +
         R"(          </topics>
          <partitions>
)" + partitions + R"(          </partitions>
        </publish>
        <subscribe>
          <topics>
            <topic>*</topic>
          </topics>
          <partitions>
            <partition>*</partition>
          </partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

}  // namespace plume::scenarios::security
