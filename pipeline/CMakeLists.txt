# pipeline/: libsoftgl, our software OpenGL 1.x implementation with an
# OSMesa-compatible API.
#   softgl_core  static (PIC) library, public include dir pipeline/include
#   softgl       libsoftgl.so: softgl_core whole-archive, exports only
#                gl*, OSMesa* and softgl_* (softgl.map)

set(SOFTGL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${SOFTGL_GEN_DIR}/vertex_variants.cpp ${SOFTGL_GEN_DIR}/vertex_variants_names.inc
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SOFTGL_GEN_DIR}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen/gen_vertex_variants.py
          ${GLTAPE_KHRONOS_DIR}/gl.xml ${SOFTGL_GEN_DIR}/vertex_variants.cpp
          ${SOFTGL_GEN_DIR}/vertex_variants_names.inc
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen/gen_vertex_variants.py ${GLTAPE_KHRONOS_DIR}/gl.xml
  COMMENT "Generating softgl vertex attribute variants"
  VERBATIM)

add_library(softgl_core STATIC
  src/math.cpp
  src/framebuffer.cpp
  src/state.cpp
  src/vertex.cpp
  src/arrays.cpp
  src/transform.cpp
  src/lighting.cpp
  src/light_state.cpp
  src/clip.cpp
  src/primitive.cpp
  src/raster_triangle.cpp
  src/raster_textured.cpp
  src/raster_queue.cpp
  src/pixel_alloc.cpp
  src/raster_line.cpp
  src/raster_point.cpp
  src/fragment.cpp
  src/clear_read.cpp
  src/get.cpp
  src/get_part2.cpp
  src/texture_object.cpp
  src/texture_sample.cpp
  src/texture_env.cpp
  src/texgen.cpp
  src/fog.cpp
  src/display_list.cpp
  src/raster_pos.cpp
  src/bitmap.cpp
  src/pixel_transfer.cpp
  src/draw_pixels.cpp
  src/accum.cpp
  src/select_feedback.cpp
  src/evaluators.cpp
  src/buffer_objects.cpp
  src/queries.cpp
  src/get_part3.cpp
  src/framebuffer_object.cpp
  src/api_completion.cpp
  src/osmesa.cpp
  src/proc_table.cpp
  ${SOFTGL_GEN_DIR}/vertex_variants.cpp)
set_target_properties(softgl_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(softgl_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${SOFTGL_GEN_DIR})
target_compile_definitions(softgl_core PRIVATE GL_GLEXT_PROTOTYPES=1)
# Determinism: no fused multiply-add contraction, so any machine (and any
# instruction set a build picks) computes the same roundings.
target_compile_options(softgl_core PRIVATE -ffp-contract=off)

# libsoftgl.so
add_library(softgl SHARED ${CMAKE_CURRENT_SOURCE_DIR}/src/empty.cpp)
target_link_libraries(softgl PRIVATE -Wl,--whole-archive softgl_core -Wl,--no-whole-archive)
target_link_options(softgl PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/softgl.map
                    -Wl,--no-undefined)
target_include_directories(softgl INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(softgl PROPERTIES OUTPUT_NAME softgl LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/softgl.map)

# Example: a lit sphere rendered to PNG through libsoftgl's OSMesa API.
find_package(PNG)
if(PNG_FOUND)
  add_executable(softgl_sphere_png examples/sphere_png.c)
  target_link_libraries(softgl_sphere_png PRIVATE softgl PNG::PNG m)
endif()
