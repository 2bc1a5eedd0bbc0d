# bench/replay: replay cost of gltape against apitrace (eglretrace/glretrace)
# on the same programs and the same backend (Mesa llvmpipe). Run with
# `cmake --build BUILD --target bench-replay` or bench/replay/run.sh BUILD.
if(NOT TARGET gltape_replay)
  return()
endif()
add_executable(bench-replay-storm-trace storm_trace.cpp)
target_link_libraries(bench-replay-storm-trace PRIVATE gltape_format)
target_link_libraries(bench-replay-storm-trace PRIVATE gltape_warnings)
set(bench_replay_deps gltape bench-replay-storm-trace)
foreach(t prog-storm gltape-capture)
  if(TARGET ${t})
    list(APPEND bench_replay_deps ${t})
  endif()
endforeach()
add_custom_target(bench-replay
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
  DEPENDS ${bench_replay_deps}
  USES_TERMINAL
  COMMENT "Replay cost: gltape replay vs apitrace eglretrace/glretrace")
