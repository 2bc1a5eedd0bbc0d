# tests/conformance (label "conformance"): policies on constructed images,
# reports (escaping, JSON, JUnit), and `gltape compare` end to end on
# synthetic traces written with TraceWriter.
add_executable(conformance_unit_tests policy_test.cpp policy_neighbourhood_test.cpp report_test.cpp)
target_link_libraries(conformance_unit_tests PRIVATE gltape_conformance GTest::gtest_main)
target_link_libraries(conformance_unit_tests PRIVATE gltape_warnings)
include(GoogleTest)
gtest_discover_tests(conformance_unit_tests TEST_PREFIX conformance. PROPERTIES LABELS conformance DISCOVERY_TIMEOUT 60)

if(TARGET gltape_replay)
  add_executable(conformance_e2e_tests compare_e2e_test.cpp compare_sides_test.cpp pixel_history_test.cpp)
  target_link_libraries(conformance_e2e_tests PRIVATE gltape_conformance gltape_replay gltape_format GTest::gtest_main)
  target_link_libraries(conformance_e2e_tests PRIVATE gltape_warnings)
  target_include_directories(conformance_e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(conformance_e2e_tests PRIVATE GLTAPE_BIN="$<TARGET_FILE:gltape>")
  add_dependencies(conformance_e2e_tests gltape)
  gtest_discover_tests(conformance_e2e_tests TEST_PREFIX conformance. PROPERTIES LABELS conformance DISCOVERY_TIMEOUT 60)
endif()

# Stored reference frames (replay --save-frames, compare frames:FILE) and --expect, end to end.
if(TARGET gltape_replay)
  add_executable(conformance_frames_tests compare_frames_test.cpp)
  target_link_libraries(conformance_frames_tests PRIVATE gltape_conformance gltape_replay gltape_format GTest::gtest_main)
  target_link_libraries(conformance_frames_tests PRIVATE gltape_warnings)
  target_include_directories(conformance_frames_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(conformance_frames_tests PRIVATE GLTAPE_BIN="$<TARGET_FILE:gltape>"
                             GLTAPE_TRACES="${PROJECT_SOURCE_DIR}/traces")
  add_dependencies(conformance_frames_tests gltape)
  gtest_discover_tests(conformance_frames_tests TEST_PREFIX conformance. PROPERTIES LABELS conformance DISCOVERY_TIMEOUT 60)
endif()

# The corpus: each committed trace (traces/*.gltape, made by
# traces/capture-all.sh) is registered twice:
#  - golden: soft's buffers against the committed hashes in traces/golden/
#    (catches any change of our pipeline's output, no system GL needed);
#  - soft-vs-osmesa under the default policy, with the frames listed in
#    traces/known-differences.txt (each with its reason, a defect of ours or a
#    documented difference) expected to differ (compare --expect).
if(TARGET gltape_replay)
  file(GLOB GLTAPE_CORPUS_TRACES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/traces/*.gltape)
  set(known_file ${PROJECT_SOURCE_DIR}/traces/known-differences.txt)
  foreach(trace IN LISTS GLTAPE_CORPUS_TRACES)
    get_filename_component(name ${trace} NAME_WE)
    add_test(NAME conformance.corpus.${name}.golden
             COMMAND gltape compare --a soft --b soft --golden ${PROJECT_SOURCE_DIR}/traces/golden ${trace})
    set_tests_properties(conformance.corpus.${name}.golden PROPERTIES LABELS conformance TIMEOUT 600)
    # determinism: the same hashes whatever the rasterization thread count
    foreach(threads 1 5)
      add_test(NAME conformance.corpus.${name}.golden-threads-${threads}
               COMMAND gltape compare --a soft --b soft --golden ${PROJECT_SOURCE_DIR}/traces/golden ${trace})
      set_tests_properties(conformance.corpus.${name}.golden-threads-${threads} PROPERTIES
                           LABELS conformance TIMEOUT 600 ENVIRONMENT SOFTGL_THREADS=${threads})
    endforeach()
    # determinism across machines: the scalar loops of a CPU without AVX2 give the same hashes
    add_test(NAME conformance.corpus.${name}.golden-no-simd
             COMMAND gltape compare --a soft --b soft --golden ${PROJECT_SOURCE_DIR}/traces/golden ${trace})
    set_tests_properties(conformance.corpus.${name}.golden-no-simd PROPERTIES
                         LABELS conformance TIMEOUT 600 ENVIRONMENT SOFTGL_SIMD=0)
    # ... and the AVX2 loops of a CPU without AVX-512
    add_test(NAME conformance.corpus.${name}.golden-avx2
             COMMAND gltape compare --a soft --b soft --golden ${PROJECT_SOURCE_DIR}/traces/golden ${trace})
    set_tests_properties(conformance.corpus.${name}.golden-avx2 PROPERTIES
                         LABELS conformance TIMEOUT 600 ENVIRONMENT SOFTGL_SIMD=avx2)
    # the frames listed in traces/known-differences.txt are expected to
    # differ; one that matches now fails the test until its line goes
    add_test(NAME conformance.corpus.${name}.soft-vs-osmesa
             COMMAND gltape compare --a soft --b osmesa --tolerance default --bisect --expect ${known_file} ${trace})
    set_tests_properties(conformance.corpus.${name}.soft-vs-osmesa PROPERTIES LABELS conformance TIMEOUT 600
                         FAIL_REGULAR_EXPRESSION " fixed \\(remove the line ")
  endforeach()
endif()
