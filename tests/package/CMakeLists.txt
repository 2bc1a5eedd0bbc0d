# tests/package (label "package"): `cmake --install` of this build into a
# fresh prefix, then examples/softgl-triangle configured with
# find_package(gltape), built and run against it, and the installed gltape
# CLI's capture checked to preload the installed shim (package_test.cmake).
if(NOT TARGET softgl OR NOT TARGET gltape OR NOT TARGET gltape-capture)
  return()
endif()
# A sanitized libsoftgl.so needs its runtime in the example too.
set(package_c_flags "")
if(GLTAPE_SANITIZE)
  set(package_c_flags "-fsanitize=address,undefined")
elseif(GLTAPE_TSAN)
  set(package_c_flags "-fsanitize=thread")
endif()
add_test(NAME package.softgl-triangle
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/softgl-triangle
          -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/softgl-triangle
          -DGENERATOR=${CMAKE_GENERATOR}
          -DC_COMPILER=${CMAKE_C_COMPILER}
          -DC_FLAGS=${package_c_flags}
          -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(package.softgl-triangle PROPERTIES LABELS package TIMEOUT 300
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
