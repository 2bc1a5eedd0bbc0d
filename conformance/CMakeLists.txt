# conformance/: image comparison under tolerance policies, lockstep comparison
# of two backends, bisection, and the HTML / JUnit / JSON reports.
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(gltape_conformance STATIC
  src/policy.cpp
  src/image_compare.cpp
  src/frame_operations.cpp
  src/results.cpp
  src/report_images.cpp
  src/report.cpp)
target_include_directories(gltape_conformance PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gltape_conformance PUBLIC gltape_format PRIVATE PNG::PNG nlohmann_json::nlohmann_json)
target_link_libraries(gltape_conformance PRIVATE gltape_warnings)

# The lockstep comparison drives backends through the Replayer (replay/).
if(TARGET gltape_replay)
  target_sources(gltape_conformance PRIVATE src/compare.cpp src/compare_run.cpp src/compare_side.cpp
    src/compare_side_local.cpp src/compare_side_process.cpp src/compare_side_frames.cpp src/pixel_history.cpp)
  target_link_libraries(gltape_conformance PUBLIC gltape_replay)
  target_compile_definitions(gltape_conformance PUBLIC GLTAPE_HAVE_COMPARE=1)
endif()
