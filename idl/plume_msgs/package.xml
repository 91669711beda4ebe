<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>plume_msgs</name>
  <version>0.1.0</version>
  <description>plume-swarm's wire contract as a ROS 2 interface package: the same msg/*.idl files
    plume-swarm's own build generates with fastddsgen (see ../README.md, "ROS 2").</description>
  <maintainer email="plume-swarm@example.invalid">plume-swarm</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
