# One test folder per source folder; each registers its GoogleTest programs
# with CTest (gtest_discover_tests).
# A missing folder is a configure error.
foreach(area components world vehicles scenarios bus_run report cluster)
  add_subdirectory(${area})
endforeach()

# No file includes what its folder may not depend on (README "Layout").
add_test(NAME IncludeRules
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/include_rules.cmake)

# The framework from another tree: install into an empty prefix, build
# examples/out_of_tree against it alone, run it on both buses, build the .deb.
add_test(NAME InstallAndOutOfTreeExample
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/install_and_build_example.sh
                 ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/install_test)
set_tests_properties(InstallAndOutOfTreeExample PROPERTIES TIMEOUT 900)
