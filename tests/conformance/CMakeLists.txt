# tests/conformance: policies on constructed images, reports, end-to-end compare.
add_executable(conformance_unit_tests policy_test.cpp)
target_link_libraries(conformance_unit_tests PRIVATE gltape_conformance GTest::gtest_main)
add_test(NAME conformance.unit COMMAND conformance_unit_tests)
set_tests_properties(conformance.unit PROPERTIES LABELS conformance)
