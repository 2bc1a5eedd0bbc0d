# tests/conformance (label "conformance"): policies on constructed images,
# reports (escaping, JSON, JUnit), and `gltape compare` end to end on
# synthetic traces written with TraceWriter.
add_executable(conformance_unit_tests policy_test.cpp report_test.cpp)
target_link_libraries(conformance_unit_tests PRIVATE gltape_conformance GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(conformance_unit_tests TEST_PREFIX conformance. PROPERTIES LABELS conformance DISCOVERY_TIMEOUT 60)

if(TARGET gltape_replay)
  add_executable(conformance_e2e_tests compare_e2e_test.cpp)
  target_link_libraries(conformance_e2e_tests PRIVATE gltape_conformance gltape_replay gltape_format GTest::gtest_main)
  target_include_directories(conformance_e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(conformance_e2e_tests PRIVATE GLTAPE_BIN="$<TARGET_FILE:gltape>")
  add_dependencies(conformance_e2e_tests gltape)
  gtest_discover_tests(conformance_e2e_tests TEST_PREFIX conformance. PROPERTIES LABELS conformance DISCOVERY_TIMEOUT 60)
endif()

# The corpus: each committed trace (traces/*.gltape, made by
# traces/capture-all.sh) compared soft vs osmesa under the default policy.
if(TARGET gltape_replay)
  file(GLOB GLTAPE_CORPUS_TRACES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/traces/*.gltape)
  foreach(trace IN LISTS GLTAPE_CORPUS_TRACES)
    get_filename_component(name ${trace} NAME_WE)
    add_test(NAME conformance.corpus.${name}.soft-vs-osmesa
             COMMAND gltape compare --a soft --b osmesa --tolerance default --bisect ${trace})
    set_tests_properties(conformance.corpus.${name}.soft-vs-osmesa PROPERTIES LABELS conformance TIMEOUT 600)
  endforeach()
endif()
