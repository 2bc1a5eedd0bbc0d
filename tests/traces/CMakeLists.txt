# Each corpus program captured again under Xvfb must replay on soft to the
# committed golden hashes (traces/golden/), as the committed trace does.
get_property(scene_targets GLOBAL PROPERTY GLTAPE_SCENE_TARGETS)
foreach(target IN LISTS scene_targets)
  string(REGEX REPLACE "^scene-" "" name ${target})
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/traces/golden/${name}.hashes)
    continue()
  endif()
  add_test(NAME traces.recapture.${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/programs/run-under-xvfb.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/recapture.sh $<TARGET_FILE:gltape> $<TARGET_FILE:${target}>
                   ${name} ${PROJECT_SOURCE_DIR}/traces/golden 3)
  set_tests_properties(traces.recapture.${name} PROPERTIES
    LABELS traces SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK xvfb)
endforeach()
