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

# Programs of tests/programs traced with apitrace and captured with gltape
# under Xvfb; the imported trace must replay to the captured one's frames
# (import_program.sh): mapped-buffer writes (apitrace's memcpy records),
# glInterleavedArrays of client memory, EGL configs derived from the request.
function(gltape_import_program_test name api target)
  if(NOT TARGET ${target} OR NOT TARGET gltape-capture)
    return()
  endif()
  add_test(NAME import.program.${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/programs/run-under-xvfb.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/import_program.sh $<TARGET_FILE:gltape> ${api} $<TARGET_FILE:${target}>
                   ${ARGN})
  set_tests_properties(import.program.${name} PROPERTIES
    LABELS import SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK xvfb ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endfunction()
gltape_import_program_test(mapped-buffers gl prog-mapped-buffers --frames 4)
gltape_import_program_test(interleaved-arrays gl prog-interleaved-arrays --frames 3)
# Mesa's EGL has no depth-0 stencil-8 config: stencil 8 alone gets depth 24.
gltape_import_program_test(egl-config-stencil egl prog-egl-config --frames 2)
gltape_import_program_test(egl-config-no-depth egl prog-egl-config --frames 2 --depth 0 --stencil 0)
gltape_import_program_test(egl-config-alpha egl prog-egl-config --frames 2 --alpha 8 --depth 16 --stencil 0)
