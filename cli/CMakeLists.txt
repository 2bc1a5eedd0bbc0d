# cli/: the gltape command. Each subcommand is one cmd_*.cpp.
add_executable(gltape
  main.cpp range.cpp cmd_info.cpp cmd_dump.cpp cmd_capture.cpp cmd_replay.cpp cmd_compare.cpp cmd_report.cpp cmd_history.cpp cmd_view.cpp
  cmd_import.cpp)
target_compile_definitions(gltape PRIVATE GLTAPE_VERSION="${PROJECT_VERSION}")
target_include_directories(gltape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(GLTAPE_SANITIZER_RUNTIME)
  target_compile_definitions(gltape PRIVATE GLTAPE_SANITIZER_RUNTIME="${GLTAPE_SANITIZER_RUNTIME}")
endif()
target_link_libraries(gltape PRIVATE gltape_format)
target_link_libraries(gltape PRIVATE gltape_warnings)
foreach(lib gltape_replay gltape_conformance)
  if(TARGET ${lib})
    target_link_libraries(gltape PRIVATE ${lib})
  endif()
endforeach()
if(TARGET gltape_viewer)
  target_link_libraries(gltape PRIVATE gltape_viewer)
  target_compile_definitions(gltape PRIVATE GLTAPE_HAVE_VIEWER=1)
endif()
if(TARGET gltape_import)
  target_link_libraries(gltape PRIVATE gltape_import)
  target_compile_definitions(gltape PRIVATE GLTAPE_HAVE_IMPORT=1)
endif()
# The software pipeline is linked in, its gl* names kept out of the global
# symbol scope so a dlopen'ed Mesa can never bind to them (docs/DESIGN.md).
target_link_options(gltape PRIVATE -Wl,--exclude-libs,ALL)
# One translation unit for the subcommands: each includes CLI11, whose
# inline code would otherwise be compiled once per cmd_*.cpp (most of the
# command's build time).
set_target_properties(gltape PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
