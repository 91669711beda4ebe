# plume_msgs as a ROS 2 interface package, over the same .idl files
# plume-swarm's build generates with fastddsgen: `colcon build` in a ROS 2
# workspace holding (or linking) this folder. plume-swarm's own build does not
# read this file (idl/CMakeLists.txt does not add it).
cmake_minimum_required(VERSION 3.8)
project(plume_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/LcdpEvent.idl"
  "msg/PlumeSnapshot.idl"
  "msg/Pose2D.idl"
  "msg/RunInfo.idl"
  "msg/RunStatus.idl"
  "msg/SensorReading.idl"
  "msg/SensorSample.idl"
  "msg/SourceDeclaration.idl"
  "msg/VehicleAnnounce.idl"
  "msg/VehicleAssignment.idl"
  "msg/VehicleState.idl"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
