# bench/capture/: `cmake --build BUILD --target bench-capture` prints the
# capture cost per call and bytes per call against untraced and apitrace
# (capture_bench.sh; not a ctest: it needs a quiet machine).
if(NOT TARGET gltape-capture OR NOT TARGET gltape OR NOT TARGET prog-storm)
  return()
endif()
find_package(GLUT)
find_package(OpenGL)
if(TARGET GLUT::GLUT AND TARGET OpenGL::GL)
  add_executable(bench-capture-call-cost call_cost.c)
  target_link_libraries(bench-capture-call-cost PRIVATE GLUT::GLUT OpenGL::GL)
  target_link_libraries(bench-capture-call-cost PRIVATE gltape_warnings)
  set(call_cost_target bench-capture-call-cost)
  set(call_cost_file $<TARGET_FILE:bench-capture-call-cost>)
endif()
add_custom_target(bench-capture
  COMMAND ${CMAKE_COMMAND} -E env "CALL_COST=${call_cost_file}"
          ${CMAKE_CURRENT_SOURCE_DIR}/capture_bench.sh $<TARGET_FILE:gltape> $<TARGET_FILE:prog-storm> 3
  DEPENDS gltape gltape-capture prog-storm ${call_cost_target}
  USES_TERMINAL
  COMMENT "capture cost per call vs untraced and apitrace")
