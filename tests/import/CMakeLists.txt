# gltape import (import/): converter unit tests on apitrace traces built in
# the test, and corpus programs traced with apitrace under Xvfb, imported and
# replayed to the goldens (import_corpus.sh).
if(NOT TARGET gltape_import)
  return()
endif()

add_executable(import_tests apitrace_import_test.cpp)
target_link_libraries(import_tests PRIVATE gltape_import gltape_format Snappy::snappy GTest::gtest_main)
target_link_libraries(import_tests PRIVATE gltape_warnings)
add_test(NAME import.unit COMMAND import_tests)
set_tests_properties(import.unit PROPERTIES LABELS import TIMEOUT 120)

get_property(scene_targets GLOBAL PROPERTY GLTAPE_SCENE_TARGETS)
foreach(target IN LISTS scene_targets)
  string(REGEX REPLACE "^scene-" "" name ${target})
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/traces/golden/${name}.hashes OR NOT EXISTS ${PROJECT_SOURCE_DIR}/traces/${name}.gltape)
    continue()
  endif()
  add_test(NAME import.corpus.${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/programs/run-under-xvfb.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/import_corpus.sh $<TARGET_FILE:gltape> $<TARGET_FILE:${target}>
                   ${name} ${PROJECT_SOURCE_DIR}/traces/golden 3 ${PROJECT_SOURCE_DIR}/traces/${name}.gltape
                   ${PROJECT_SOURCE_DIR}/traces/known-differences.txt)
  set_tests_properties(import.corpus.${name} PROPERTIES
    LABELS import SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK xvfb)
endforeach()
