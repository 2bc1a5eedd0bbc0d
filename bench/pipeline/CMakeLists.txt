# bench/pipeline: replay speed of the soft backend against Mesa llvmpipe and
# softpipe on the corpus, on glxgears and on TRACE_DIR="DIR..." (first frame
# and steady state apart). Run with
# `cmake --build BUILD --target bench-pipeline` or bench/pipeline/run.sh BUILD.
if(NOT TARGET gltape)
  return()
endif()
set(bench_pipeline_deps gltape)
if(TARGET gltape-capture)
  list(APPEND bench_pipeline_deps gltape-capture)
endif()
add_custom_target(bench-pipeline
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
  DEPENDS ${bench_pipeline_deps}
  USES_TERMINAL
  COMMENT "Replay speed: soft vs llvmpipe vs softpipe")
