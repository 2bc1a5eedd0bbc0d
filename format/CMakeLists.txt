# format/: the API model (generated from gl.xml/glx.xml at build time) and the trace format.
set(GEN_DIR ${CMAKE_BINARY_DIR}/generated)
set(GEN_OUT
  ${GEN_DIR}/gltape/api_table.cpp
  ${GEN_DIR}/gltape/api_ids.h
  ${GEN_DIR}/gltape/gl_functions.inc
  ${GEN_DIR}/gltape/glx_functions.inc
  ${GEN_DIR}/gltape/egl_functions.inc)
set(GLTAPE_GLAPI_DEPS
  ${CMAKE_CURRENT_SOURCE_DIR}/gen/glapi.py
  ${CMAKE_CURRENT_SOURCE_DIR}/gen/param_sizes.txt
  ${CMAKE_CURRENT_SOURCE_DIR}/gen/egl_functions.txt
  ${GLTAPE_KHRONOS_DIR}/gl.xml
  ${GLTAPE_KHRONOS_DIR}/glx.xml
  CACHE INTERNAL "Inputs of the API model: other layers' generators depend on them")
add_custom_command(
  OUTPUT ${GEN_OUT}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen/gen_api_table.py ${GLTAPE_KHRONOS_DIR} ${GEN_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen/gen_api_table.py ${GLTAPE_GLAPI_DEPS}
  COMMENT "Generating the API model from gl.xml")
add_custom_target(gltape_api_gen DEPENDS ${GEN_OUT})

add_library(gltape_api STATIC src/api_model.cpp ${GEN_DIR}/gltape/api_table.cpp)
add_dependencies(gltape_api gltape_api_gen)
target_include_directories(gltape_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${GEN_DIR})
target_link_libraries(gltape_api PRIVATE gltape_warnings)

add_library(gltape_format STATIC src/checksum.cpp src/trace_writer.cpp src/trace_reader.cpp src/call_format.cpp src/gl_sizes.cpp
  src/frames_file.cpp)
target_link_libraries(gltape_format PUBLIC gltape_api PRIVATE PkgConfig::ZSTD Threads::Threads)
target_link_libraries(gltape_format PRIVATE gltape_warnings)
