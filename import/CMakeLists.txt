# import/: `gltape import`, apitrace traces into gltape traces (import/README.md).
# Needs Debian's snappy (libsnappy-dev); without it the import is left out
# and `gltape import` says so.
find_package(Snappy CONFIG QUIET GLOBAL)  # GLOBAL: tests/import links it too
if(NOT Snappy_FOUND)
  message(STATUS "import: snappy not found (apt-get install libsnappy-dev): gltape import left out")
  return()
endif()

add_library(gltape_import STATIC src/apitrace_reader.cpp src/apitrace_import.cpp)
target_include_directories(gltape_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gltape_import PUBLIC gltape_format PRIVATE Snappy::snappy gltape_warnings)
