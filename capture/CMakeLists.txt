# capture/: libgltape-capture.so, the LD_PRELOAD shim (see README.md).
# Wrappers are generated at build time from the API model by gen/gen_wrappers.py.
set(CAPTURE_GEN ${CMAKE_BINARY_DIR}/generated/capture/wrappers.cpp)
add_custom_command(
  OUTPUT ${CAPTURE_GEN}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen/gen_wrappers.py ${GLTAPE_KHRONOS_DIR} ${CAPTURE_GEN}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen/gen_wrappers.py ${GLTAPE_GLAPI_DEPS}
  COMMENT "Generating the capture wrappers from the API model")

# libzstd linked statically, so the shim adds no library to the host but libc's.
find_library(GLTAPE_ZSTD_STATIC NAMES libzstd.a)
if(NOT GLTAPE_ZSTD_STATIC)
  message(WARNING "capture: libzstd.a not found, the shim links libzstd.so")
  set(GLTAPE_ZSTD_STATIC PkgConfig::ZSTD)
endif()

add_library(gltape-capture SHARED
  src/shim.cpp src/resolve.cpp src/contexts.cpp src/sizes.cpp src/hooks_wsi.cpp src/hooks_gl.cpp
  ${CAPTURE_GEN})
add_dependencies(gltape-capture gltape_api gltape_format)
target_include_directories(gltape-capture PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
  $<TARGET_PROPERTY:gltape_api,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(gltape-capture PRIVATE GLTAPE_VERSION="${PROJECT_VERSION}")
set_target_properties(gltape-capture PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
target_compile_options(gltape-capture PRIVATE -fno-plt)
# The format libraries by file, not by target: their interface would add the
# shared libzstd.so.
target_link_libraries(gltape-capture PRIVATE
  $<TARGET_FILE:gltape_format> $<TARGET_FILE:gltape_api> ${GLTAPE_ZSTD_STATIC} Threads::Threads ${CMAKE_DL_LIBS})
target_link_libraries(gltape-capture PRIVATE gltape_warnings)
target_link_options(gltape-capture PRIVATE
  -static-libstdc++ -static-libgcc
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map
  -Wl,--exclude-libs,ALL -Wl,-z,defs -Wl,-z,now -Wl,-Bsymbolic)
