# Each layer's tests live in tests/<layer>/ with their own CMakeLists.txt.
foreach(layer format pipeline capture replay conformance traces cli programs package viewer import)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
