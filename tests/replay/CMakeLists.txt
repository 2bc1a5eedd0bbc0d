# Replay tests (label "replay"): synthetic traces written with TraceWriter,
# replayed on soft, osmesa and egl (each skipped when not available here).
if(NOT TARGET gltape_replay)
  return()
endif()
add_executable(replay_tests replay_test.cpp)
target_link_libraries(replay_tests PRIVATE gltape_replay gltape_format GTest::gtest_main)
target_compile_definitions(replay_tests PRIVATE GLTAPE_BIN="$<TARGET_FILE:gltape>")
add_dependencies(replay_tests gltape)
include(GoogleTest)
gtest_discover_tests(replay_tests PROPERTIES LABELS replay DISCOVERY_TIMEOUT 60)
# The window backend needs an X server: the same tests under xvfb-run.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME replay_window_under_xvfb
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" $<TARGET_FILE:replay_tests> --gtest_filter=*/window)
  set_tests_properties(replay_window_under_xvfb PROPERTIES LABELS replay TIMEOUT 300)
endif()
