# CTest RosidlPackageListsEveryIdl (cmake -P): the ROS 2 interface package
# (idl/plume_msgs/CMakeLists.txt) must list every plume_msgs/msg/*.idl, or a
# ROS 2 build would lack a message plume puts on the wire.
#   -DPACKAGE_DIR=<source>/idl/plume_msgs
file(GLOB idls RELATIVE ${PACKAGE_DIR} ${PACKAGE_DIR}/msg/*.idl)
file(READ ${PACKAGE_DIR}/CMakeLists.txt listed)
set(missing)
foreach(idl ${idls})
  string(FIND "${listed}" "\"${idl}\"" at)
  if(at EQUAL -1)
    list(APPEND missing ${idl})
  endif()
endforeach()
if(missing)
  message(FATAL_ERROR "${PACKAGE_DIR}/CMakeLists.txt: rosidl_generate_interfaces lacks ${missing}")
endif()
