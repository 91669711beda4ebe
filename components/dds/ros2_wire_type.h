#pragma once
// ROS 2 mode on the wire: what rmw (rmw_fastrtps, rmw_cyclonedds) makes of
// an interface package's message. Its type name is
// "<package>::msg::dds_::<Message>_" and it is keyless: rosidl generates no
// key, and a keyless reader never matches a keyed writer, so ROS 2 mode
// registers the same generated types under that name with their key off.
// The encoding (XCDR1, the same members in the same order) is unchanged;
// what keyless changes is the instance logic (idl/README.md, "ROS 2").

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <string>

namespace plume::components::dds {

// "plume_msgs::msg::RunInfo" -> "plume_msgs::msg::dds_::RunInfo_"; a name
// that already is an rmw name (rosgraph_msgs::msg::dds_::Clock_) is kept.
inline std::string ros2_type_name(const std::string& idl_name) {
  if (idl_name.find("::dds_::") != std::string::npos) return idl_name;
  const auto last = idl_name.rfind("::");
  if (last == std::string::npos) return idl_name;
  return idl_name.substr(0, last) + "::dds_::" + idl_name.substr(last + 2) + "_";
}

inline void make_ros2_wire_type(eprosima::fastdds::dds::TopicDataType& type) {
  type.setName(ros2_type_name(type.getName()).c_str());
  type.m_isGetKeyDefined = false;
}

}  // namespace plume::components::dds
