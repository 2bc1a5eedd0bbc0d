# softgl-triangle: an outside project using an installed gltape's libsoftgl.
#   cmake -S examples/softgl-triangle -B build-triangle -DCMAKE_PREFIX_PATH=/path/to/gltape/prefix
#   cmake --build build-triangle && build-triangle/softgl-triangle
# (tests/package builds and runs it against a fresh install of the build.)
cmake_minimum_required(VERSION 3.25)
project(softgl_triangle LANGUAGES C)

find_package(gltape 0.1 CONFIG REQUIRED)
message(STATUS "gltape ${gltape_VERSION} from ${gltape_DIR}")

add_executable(softgl-triangle main.c)
# libsoftgl is the GL: its gl* and OSMesa* functions, <softgl/osmesa.h>
# (which takes <GL/gl.h> from the system's GL headers). No libGL.
target_link_libraries(softgl-triangle PRIVATE gltape::softgl)
target_compile_options(softgl-triangle PRIVATE -Wall -Wextra)
