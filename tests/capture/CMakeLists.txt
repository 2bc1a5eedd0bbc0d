# tests/capture/: end-to-end tests of `gltape capture` and the shim (label
# "capture"), each a case of capture_test.sh run under xvfb-run (skipped,
# status 77, without it).
if(NOT TARGET gltape-capture OR NOT TARGET gltape)
  return()
endif()
find_package(GLUT)
find_package(OpenGL)
if(TARGET GLUT::GLUT AND TARGET OpenGL::GL)
  add_executable(capture-test-arrays arrays.c)
  target_link_libraries(capture-test-arrays PRIVATE GLUT::GLUT OpenGL::GL)
  target_link_libraries(capture-test-arrays PRIVATE gltape_warnings)
endif()
# lookups outside the model, reported only when called (procaddress); its
# own functions are exported so that it can dlsym them (--self)
find_package(X11)
find_package(Threads)
if(TARGET OpenGL::GL AND TARGET X11::X11 AND TARGET Threads::Threads)
  add_executable(capture-test-procaddress procaddress.c)
  target_include_directories(capture-test-procaddress PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../programs)
  target_compile_options(capture-test-procaddress PRIVATE -Wall -Wextra)
  target_link_libraries(capture-test-procaddress PRIVATE OpenGL::GL X11::X11 Threads::Threads ${CMAKE_DL_LIBS})
  target_link_libraries(capture-test-procaddress PRIVATE gltape_warnings)
  set_target_properties(capture-test-procaddress PROPERTIES ENABLE_EXPORTS ON)
endif()
# fault injection: trace writes fail with EIO after 64 KiB (write-eio)
add_library(capture-test-fail-write SHARED fail_write.c)
target_link_libraries(capture-test-fail-write PRIVATE ${CMAKE_DL_LIBS})
target_link_libraries(capture-test-fail-write PRIVATE gltape_warnings)
set(capture_cases arrays procaddress scene scene-frames glxgears glfw sdl glx egl-x11 egl-surfaceless threads fork readpixels
    before-context exit-with-threads snapshots no-overwrite exec full-disk write-eio read-only-dir sigkill sigterm sigint)
foreach(c IN LISTS capture_cases)
  add_test(NAME capture.${c} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/capture_test.sh ${c})
  set_tests_properties(capture.${c} PROPERTIES
    LABELS capture SKIP_RETURN_CODE 77 TIMEOUT 120 RESOURCE_LOCK xvfb
    ENVIRONMENT "GLTAPE=$<TARGET_FILE:gltape>;PROGS=${CMAKE_BINARY_DIR}/tests/programs;HERE=${CMAKE_CURRENT_BINARY_DIR};SCENES=${CMAKE_BINARY_DIR}/traces;FAIL_WRITE_LIB=$<TARGET_FILE:capture-test-fail-write>;SANITIZER_RUNTIME=${GLTAPE_SANITIZER_RUNTIME}")
endforeach()
