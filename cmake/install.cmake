# What `cmake --install BUILD [--prefix P]` puts in place, and the CMake package
# (find_package(gltape CONFIG)) an outside project uses:
#   bin/gltape                           the CLI (gltape::gltape)
#   lib/gltape/libgltape-capture.so      the capture shim gltape preloads; the
#                                        CLI looks for it at ../lib/gltape/
#                                        (gltape::capture)
#   LIBDIR/libsoftgl.so, include/softgl/ the software GL (gltape::softgl)
#   LIBDIR/cmake/gltape/                 gltapeConfig.cmake and the targets
include(CMakePackageConfigHelpers)

set(GLTAPE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gltape CACHE STRING
    "Where the gltape CMake package goes, relative to the prefix")
mark_as_advanced(GLTAPE_INSTALL_CMAKEDIR)

install(TARGETS softgl gltape EXPORT gltapeTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The shim in a folder of its own (nothing links it; it is only preloaded), at
# bin/../lib/gltape/ whatever LIBDIR is: where cli/cmd_capture.cpp looks.
set_target_properties(gltape-capture PROPERTIES EXPORT_NAME capture)
install(TARGETS gltape-capture EXPORT gltapeTargets LIBRARY DESTINATION lib/gltape)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/pipeline/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

install(EXPORT gltapeTargets NAMESPACE gltape:: DESTINATION ${GLTAPE_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/gltapeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/gltapeConfig.cmake
  INSTALL_DESTINATION ${GLTAPE_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gltapeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gltapeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/gltapeConfigVersion.cmake
  DESTINATION ${GLTAPE_INSTALL_CMAKEDIR})
