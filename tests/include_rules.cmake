# The house's arrows run one way (README "Layout"). Run as
#   cmake -DROOT=<source dir> -P tests/include_rules.cmake
# Fails naming each file that includes what its folder may not depend on.
set(problems "")

# rule(<globs, one folder each> <regex of forbidden includes> <why>), skipping files
# that match the optional EXCEPT regex.
function(rule globs forbidden why)
  cmake_parse_arguments(R "" "EXCEPT" "" ${ARGN})
  file(GLOB files RELATIVE ${ROOT} ${globs})
  foreach(f ${files})
    if(R_EXCEPT AND f MATCHES "${R_EXCEPT}")
      continue()
    endif()
    file(STRINGS ${ROOT}/${f} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${lines})
      if(line MATCHES "${forbidden}")
        set(problems "${problems}\n  ${f}: ${line} (${why})")
      endif()
    endforeach()
  endforeach()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()

set(pure_core_forbidden "[\"<](components/|scenarios/|vehicles/component/|world/service/|nlohmann/|fastdds/|fastrtps/|fastcdr/|plume_msgs/|CLI/)")
rule("${ROOT}/world/*.h;${ROOT}/world/*.cpp" "${pure_core_forbidden}|\"vehicles/"
     "the world core depends on Eigen and the standard library only"
     EXCEPT "^world/(service/|world_config\\.h)")
rule("${ROOT}/vehicles/*.h;${ROOT}/vehicles/*.cpp" "${pure_core_forbidden}|\"world/"
     "the vehicles core depends on Eigen and the standard library only"
     EXCEPT "^vehicles/(component/|vehicle_config\\.)")
rule("${ROOT}/components/*.h;${ROOT}/components/*.cpp;${ROOT}/components/*/*.h;${ROOT}/components/*/*.cpp" "\"(world|vehicles|scenarios)/"
     "components/ is the framework and knows no area")
rule("${ROOT}/world/service/*.h;${ROOT}/world/service/*.cpp" "\"(vehicles|scenarios)/"
     "the world service depends on the world core and components only")
rule("${ROOT}/vehicles/component/*.h;${ROOT}/vehicles/component/*.cpp" "\"(world|scenarios)/"
     "the vehicle component depends on the vehicles core and components only")
rule("${ROOT}/scenarios/*.h;${ROOT}/scenarios/*.cpp" "\"scenarios/(app|bus_run|report)/"
     "the scenarios library sits below bus_run, report and the host")
rule("${ROOT}/scenarios/bus_run/*.h;${ROOT}/scenarios/bus_run/*.cpp" "\"scenarios/(app|report)/"
     "bus_run sits below the report and the host")
rule("${ROOT}/scenarios/report/*.h;${ROOT}/scenarios/report/*.cpp" "\"scenarios/(app|bus_run)/"
     "the report reads results folders; it sits below the host")

if(problems)
  message(FATAL_ERROR "includes against the house's layout:${problems}")
endif()
