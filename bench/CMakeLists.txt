# Google Benchmark programs, one per area; see README "Measured".
# A missing folder is a configure error.
foreach(area components world vehicles scenarios bus_run)
  add_subdirectory(${area})
endforeach()
