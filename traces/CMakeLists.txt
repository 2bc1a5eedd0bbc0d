# traces/: the corpus of GL 1.x scene programs (freeglut + GLU, immediate
# mode). Each traces/src/<name>.c becomes the executable scene-<name>; they
# share traces/src/common/ (frame loop and arguments, OBJ loader, textures).
# Nothing is installed. The list of scene targets is published in the global
# property GLTAPE_SCENE_TARGETS for tests and capture scripts.

find_package(OpenGL REQUIRED)
find_package(GLUT REQUIRED)

set(GLTAPE_SCENES
  primitives positioning projection zbuffer-culling lighting texturing
  transparency reflection shadows bump gears text fog clipplanes lines
  motionblur picking)

add_library(scene_common STATIC
  src/common/scene.c
  src/common/obj.c
  src/common/textures.c
  src/common/stack_scene.c)
target_include_directories(scene_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(scene_common PRIVATE
  GLTAPE_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")
target_compile_options(scene_common PRIVATE -Wall -Wextra -Werror)
target_link_libraries(scene_common PUBLIC GLUT::GLUT OpenGL::GLU OpenGL::GL m)
target_link_libraries(scene_common PRIVATE gltape_warnings)

set(scene_targets "")
foreach(scene IN LISTS GLTAPE_SCENES)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${scene}.c)
    message(WARNING "traces: src/${scene}.c missing, scene-${scene} not built")
    continue()
  endif()
  add_executable(scene-${scene} src/${scene}.c)
  target_compile_options(scene-${scene} PRIVATE -Wall -Wextra -Werror)
  target_link_libraries(scene-${scene} PRIVATE scene_common)
  target_link_libraries(scene-${scene} PRIVATE gltape_warnings)
  list(APPEND scene_targets scene-${scene})
endforeach()
add_custom_target(scenes DEPENDS ${scene_targets})
set_property(GLOBAL PROPERTY GLTAPE_SCENE_TARGETS ${scene_targets})
