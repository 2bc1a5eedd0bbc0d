# bench/: benchmarks that print their figures and the ratio against the peer
# (or the issue's target) measured in the same run. Not part of ctest.
foreach(sub format capture replay pipeline conformance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
