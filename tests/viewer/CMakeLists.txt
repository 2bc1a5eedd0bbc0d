# gltape view, end to end: the page driven in headless Chromium through the
# DevTools protocol (view_test.py). Skipped (77) without chromium. The
# screenshot goes into the build tree (a test run leaves the source tree as it
# was); docs/screenshots/view.png is a copy of it, refreshed by hand.
if(NOT TARGET gltape_viewer)
  return()
endif()
add_executable(view_make_trace view_make_trace.cpp)
target_link_libraries(view_make_trace PRIVATE gltape_format gltape_warnings)

foreach(case opens call_pixels state side_by_side escaping token out_of_range screenshot pixel_history
        pixel_history_click)
  add_test(NAME view.${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/view_test.py ${case}
            --gltape $<TARGET_FILE:gltape> --traces ${PROJECT_SOURCE_DIR}/traces
            --make-trace $<TARGET_FILE:view_make_trace> --work ${CMAKE_CURRENT_BINARY_DIR}/work
            --screenshot ${CMAKE_CURRENT_BINARY_DIR}/view.png)
  # one at a time: each runs a viewer and a headless Chromium
  set_tests_properties(view.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS "viewer" RESOURCE_LOCK viewer)
endforeach()
