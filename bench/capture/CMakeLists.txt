# bench/capture/: `cmake --build BUILD --target bench-capture` prints the
# capture cost per call and bytes per call against untraced and apitrace
# (capture_bench.sh; not a ctest: it needs a quiet machine).
if(NOT TARGET gltape-capture OR NOT TARGET gltape OR NOT TARGET prog-storm)
  return()
endif()
add_custom_target(bench-capture
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/capture_bench.sh $<TARGET_FILE:gltape> $<TARGET_FILE:prog-storm> 3
  DEPENDS gltape gltape-capture prog-storm
  USES_TERMINAL
  COMMENT "capture cost per call vs untraced and apitrace")
