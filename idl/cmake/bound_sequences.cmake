# Run after fastddsgen on one interface package (cmake -P): makes every
# generated deserialize() enforce the bounds its IDL declares.
#   -DIDL_DIR=<package>/msg   the .idl files
#   -DGEN_DIR=<build>/idl_gen/<package>/msg   fastddsgen's output
#
# fastddsgen 2.3 ignores `sequence<T, N>`'s N when decoding. For a sequence of
# strings it is worse: the generated loop resizes the vector to the length
# read from the wire before reading one element, so a 12-byte sample claiming
# 4·10⁹ ids allocates and zeroes ~140 GB (found by fuzzing). Here the length is
# checked against N before the resize, and every other sequence (decoded by
# fastcdr, which already refuses a length beyond the bytes left) is checked
# after decoding. A bounded sequence whose decoding cannot be found in the
# generated code stops the build: a new fastddsgen must not drop the guard
# silently.
file(GLOB idls ${IDL_DIR}/*.idl)
foreach(idl ${idls})
  get_filename_component(name ${idl} NAME_WE)
  set(cxx ${GEN_DIR}/${name}.cxx)
  file(STRINGS ${idl} lines REGEX "sequence<")
  if(NOT lines)
    continue()
  endif()
  file(READ ${cxx} code)
  foreach(line ${lines})
    if(NOT line MATCHES "sequence<.*, *([0-9]+)> +([A-Za-z_0-9]+) *;")
      message(FATAL_ERROR "${idl}: an unbounded sequence (every sequence on the wire needs a bound): ${line}")
    endif()
    set(bound ${CMAKE_MATCH_1})
    set(field m_${CMAKE_MATCH_2})
    set(before "${code}")
    string(REPLACE "${field}.resize(sequence_size);"
                   "plume::idl::check_sequence_length(sequence_size, ${bound}u);\n        ${field}.resize(sequence_size);"
                   code "${code}")
    string(REPLACE "dcdr >> ${field};"
                   "dcdr >> ${field};\n    plume::idl::check_sequence_length(${field}.size(), ${bound}u);"
                   code "${code}")
    if(code STREQUAL before)
      message(FATAL_ERROR "${cxx}: found no decoding of ${field} to bound (fastddsgen's output changed shape)")
    endif()
  endforeach()
  file(WRITE ${cxx} "#include \"bounded_sequence.h\"\n${code}")
endforeach()
