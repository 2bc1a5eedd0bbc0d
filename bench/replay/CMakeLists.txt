# bench/replay: replay cost of gltape against apitrace (eglretrace/glretrace)
# on the same programs and the same backend (Mesa llvmpipe). Run with
# `cmake --build BUILD --target bench-replay` or bench/replay/run.sh BUILD.
if(NOT TARGET gltape_replay)
  return()
endif()
add_executable(bench-replay-storm-trace storm_trace.cpp)
target_link_libraries(bench-replay-storm-trace PRIVATE gltape_format)
add_custom_target(bench-replay
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
  DEPENDS gltape bench-replay-storm-trace
  USES_TERMINAL
  COMMENT "Replay cost: gltape replay vs apitrace eglretrace/glretrace")
