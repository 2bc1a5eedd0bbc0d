# tests/programs/: small deterministic programs that the capture tests run
# under the shim (executables prog-<name>), and ctest tests (label
# "programs") that run them and the traces/ scene programs briefly under
# xvfb-run and check that they exit 0. Nothing is installed.

find_package(OpenGL REQUIRED)
find_package(GLUT REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(PROG_X11 REQUIRED IMPORTED_TARGET x11)
pkg_check_modules(PROG_EGL IMPORTED_TARGET egl)
pkg_check_modules(PROG_GLFW IMPORTED_TARGET glfw3)
pkg_check_modules(PROG_SDL2 IMPORTED_TARGET sdl2)

set(prog_targets "")
function(gltape_program name source)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    return()
  endif()
  add_executable(prog-${name} ${source})
  target_compile_options(prog-${name} PRIVATE -Wall -Wextra)
  target_link_libraries(prog-${name} PRIVATE ${ARGN})
  target_link_libraries(prog-${name} PRIVATE gltape_warnings)
  set(prog_targets ${prog_targets} prog-${name} PARENT_SCOPE)
endfunction()

gltape_program(storm storm.c GLUT::GLUT OpenGL::GL)
gltape_program(readpixels readpixels.c GLUT::GLUT OpenGL::GLU OpenGL::GL m)
gltape_program(glx glx.c OpenGL::GL PkgConfig::PROG_X11)
gltape_program(threads threads.c OpenGL::GL PkgConfig::PROG_X11 Threads::Threads)
gltape_program(fork fork.c OpenGL::GL PkgConfig::PROG_X11)
gltape_program(before-context before_context.c OpenGL::GL PkgConfig::PROG_X11)
gltape_program(exit-with-threads exit_with_threads.c OpenGL::GL PkgConfig::PROG_X11 Threads::Threads)
if(PROG_GLFW_FOUND)
  gltape_program(glfw glfw.c PkgConfig::PROG_GLFW OpenGL::GL)
else()
  message(STATUS "tests/programs: glfw3 not found, prog-glfw not built")
endif()
if(PROG_SDL2_FOUND)
  # not linked against libGL: SDL loads it and hands out GL functions
  gltape_program(sdl sdl.c PkgConfig::PROG_SDL2)
else()
  message(STATUS "tests/programs: sdl2 not found, prog-sdl not built")
endif()
if(PROG_EGL_FOUND)
  # GL through libOpenGL (GLVND) when available: an EGL program has no GLX.
  if(TARGET OpenGL::OpenGL)
    gltape_program(egl-x11 egl_x11.c PkgConfig::PROG_EGL OpenGL::OpenGL PkgConfig::PROG_X11)
  else()
    gltape_program(egl-x11 egl_x11.c PkgConfig::PROG_EGL OpenGL::GL PkgConfig::PROG_X11)
  endif()
  # Only EGL: every GL function comes from eglGetProcAddress.
  gltape_program(egl-surfaceless egl_surfaceless.c PkgConfig::PROG_EGL)
else()
  message(STATUS "tests/programs: egl not found, prog-egl-* not built")
endif()
# fidelity/NAME.c -> prog-fidelity-NAME: small GLUT programs, each making one
# kind of readback or query that a replay must give back the same
# (tests/replay registers their tests from fidelity/fidelity_tests.cmake).
file(GLOB fidelity_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fidelity/*.c)
foreach(src IN LISTS fidelity_sources)
  get_filename_component(n ${src} NAME_WE)
  gltape_program(fidelity-${n} fidelity/${n}.c GLUT::GLUT OpenGL::GL Threads::Threads m)
endforeach()
add_custom_target(test-programs DEPENDS ${prog_targets})
set_property(GLOBAL PROPERTY GLTAPE_PROGRAM_TARGETS ${prog_targets})

# --- ctest: each program and scene runs a few frames under xvfb-run --------
set(xvfb_wrapper ${CMAKE_CURRENT_SOURCE_DIR}/run-under-xvfb.sh)
function(gltape_program_test name target)
  if(NOT TARGET ${target})
    return()
  endif()
  add_test(NAME programs.${name} COMMAND ${xvfb_wrapper} $<TARGET_FILE:${target}> ${ARGN})
  # xvfb-run -a picks a free display number, racily: run these one at a time.
  # Mesa's drivers leak at exit; in sanitizer builds that is not our bug.
  set_tests_properties(programs.${name} PROPERTIES
    LABELS programs SKIP_RETURN_CODE 77 TIMEOUT 60 RESOURCE_LOCK xvfb
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endfunction()

gltape_program_test(storm prog-storm --frames 3 --calls-per-frame 30000)
gltape_program_test(storm-triangles prog-storm --frames 2 --calls-per-frame 3000 --triangles)
gltape_program_test(readpixels prog-readpixels --frames 3)
gltape_program_test(glx prog-glx --frames 3)
gltape_program_test(threads prog-threads --frames 3)
gltape_program_test(threads-8 prog-threads --frames 2 --threads 8)
gltape_program_test(fork prog-fork --frames 3)
gltape_program_test(fork-child-exits prog-fork --frames 2 --child-exits)
gltape_program_test(before-context prog-before-context)
gltape_program_test(before-context-no-window prog-before-context --no-window)
if(TARGET prog-glfw)
  gltape_program_test(glfw prog-glfw --frames 4)
endif()
if(TARGET prog-sdl)
  gltape_program_test(sdl prog-sdl --frames 4)
endif()
if(TARGET prog-egl-x11)
  gltape_program_test(egl-x11 prog-egl-x11 --frames 3)
  gltape_program_test(egl-surfaceless prog-egl-surfaceless --frames 3)
endif()

get_property(scene_targets GLOBAL PROPERTY GLTAPE_SCENE_TARGETS)
foreach(scene IN LISTS scene_targets)
  gltape_program_test(${scene} ${scene} --frames 3 --size 256x256)
endforeach()
