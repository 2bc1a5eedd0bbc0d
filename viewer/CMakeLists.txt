# viewer/: `gltape view`, a local web UI to browse a trace (viewer/README.md).
# Needs cpp-httplib (Debian: libcpp-httplib-dev); without it the viewer is
# left out and `gltape view` says so.
# Debian builds it as a library (libcpp-httplib.so) with the options its
# pkg-config file names: the header must be compiled with the same ones.
pkg_check_modules(HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json QUIET)
if(NOT HTTPLIB_FOUND OR NOT nlohmann_json_FOUND)
  message(STATUS "viewer: cpp-httplib or nlohmann-json not found (apt-get install libcpp-httplib-dev nlohmann-json3-dev): gltape view left out")
  return()
endif()

# The page (viewer/web/) is compiled into the binary: embed_web.py writes
# every file as a byte array into web_assets.cpp.
set(GLTAPE_VIEWER_WEB_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html
  ${CMAKE_CURRENT_SOURCE_DIR}/web/view.css
  ${CMAKE_CURRENT_SOURCE_DIR}/web/view.js)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web/embed_web.py
          ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp ${GLTAPE_VIEWER_WEB_FILES}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/embed_web.py ${GLTAPE_VIEWER_WEB_FILES}
  COMMENT "Embedding the viewer's page")

add_library(gltape_viewer STATIC
  src/gl_state.cpp
  src/gl_worker.cpp
  src/replay_session.cpp
  src/server.cpp
  src/trace_index.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
target_include_directories(gltape_viewer PUBLIC include PRIVATE src)
target_link_libraries(gltape_viewer PUBLIC gltape_format
  PRIVATE gltape_replay gltape_conformance nlohmann_json::nlohmann_json PkgConfig::HTTPLIB Threads::Threads)
target_link_libraries(gltape_viewer PRIVATE gltape_warnings)
