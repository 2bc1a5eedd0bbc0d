# tests/pipeline: unit tests per stage and scene tests for libsoftgl.
# Golden images: tests/pipeline/golden/<scene>.png; refresh with
#   SOFTGL_UPDATE_GOLDEN=1 ctest -L pipeline   (then review and commit them)
find_package(PNG REQUIRED)
include(GoogleTest)

add_executable(softgl_tests
  backend.cpp
  image_compare.cpp
  scenes.cpp
  test_scenes.cpp
  test_math.cpp
  test_lighting.cpp
  test_clip.cpp
  test_raster.cpp
  test_fragment.cpp
  test_errors.cpp
  test_state.cpp
  test_osmesa.cpp
  test_arrays.cpp
  alpha_bits_test.cpp)
target_include_directories(softgl_tests PRIVATE ${CMAKE_SOURCE_DIR}/pipeline/src
                           ${CMAKE_BINARY_DIR}/pipeline/generated)
target_compile_definitions(softgl_tests PRIVATE
  GL_GLEXT_PROTOTYPES=1
  SOFTGL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SOFTGL_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# softgl_core's gl* names stay out of the dynamic symbol table, as in gltape,
# so the dlopen'ed Mesa never binds to them.
target_link_libraries(softgl_tests PRIVATE softgl_core GTest::gtest_main PNG::PNG ${CMAKE_DL_LIBS})
target_link_libraries(softgl_tests PRIVATE gltape_warnings)
target_link_options(softgl_tests PRIVATE -Wl,--exclude-libs,ALL)
# Mesa (libOSMesa, LLVM) leaks at exit; LeakSanitizer ignores only those.
gtest_discover_tests(softgl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS pipeline
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mesa.supp")
# The fast-path tests again on the scalar span loops (SOFTGL_SIMD=0): those a
# machine without AVX2 runs, and the bits they must match.
add_test(NAME FastPath.scalar-spans COMMAND softgl_tests --gtest_filter=FastPath.*)
set_tests_properties(FastPath.scalar-spans PROPERTIES LABELS pipeline
  ENVIRONMENT "SOFTGL_SIMD=0;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mesa.supp")
# ... and on the AVX2 ones where the CPU has AVX-512 (SOFTGL_SIMD=avx2).
add_test(NAME FastPath.avx2-spans COMMAND softgl_tests --gtest_filter=FastPath.*)
set_tests_properties(FastPath.avx2-spans PROPERTIES LABELS pipeline
  ENVIRONMENT "SOFTGL_SIMD=avx2;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mesa.supp")
# The window without alpha bits (alpha_bits_test.cpp) on the scalar and the
# AVX2 loops too: spans, the glAccum rows.
foreach(simd 0 avx2)
  add_test(NAME AlphaBits.simd-${simd} COMMAND softgl_tests --gtest_filter=AlphaBits.*)
  set_tests_properties(AlphaBits.simd-${simd} PROPERTIES LABELS pipeline
    ENVIRONMENT "SOFTGL_SIMD=${simd};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_mesa.supp")
endforeach()

# Part 2 (textures, texgen, fog, display lists): its own executable, sharing
# the harness (backend, image comparison, golden images) with softgl_tests.
add_executable(softgl_part2_tests
  backend.cpp
  image_compare.cpp
  gl_api_part2.cpp
  part2_scenes.cpp
  texture_test.cpp
  fog_test.cpp
  display_list_test.cpp
  textured_path_test.cpp)
target_include_directories(softgl_part2_tests PRIVATE ${CMAKE_SOURCE_DIR}/pipeline/src
                           ${CMAKE_BINARY_DIR}/pipeline/generated)
target_compile_definitions(softgl_part2_tests PRIVATE
  GL_GLEXT_PROTOTYPES=1
  SOFTGL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SOFTGL_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(softgl_part2_tests PRIVATE softgl_core GTest::gtest_main PNG::PNG ${CMAKE_DL_LIBS})
target_link_libraries(softgl_part2_tests PRIVATE gltape_warnings)
target_link_options(softgl_part2_tests PRIVATE -Wl,--exclude-libs,ALL)
gtest_discover_tests(softgl_part2_tests PROPERTIES LABELS pipeline DISCOVERY_TIMEOUT 60)
# The textured span loops again without AVX2 (SOFTGL_SIMD=0: compiled for
# the baseline x86-64): the same bits.
add_test(NAME TexturedPath.scalar-spans COMMAND softgl_part2_tests --gtest_filter=TexturedPath.*)
set_tests_properties(TexturedPath.scalar-spans PROPERTIES LABELS pipeline ENVIRONMENT "SOFTGL_SIMD=0")
# and with AVX2 but not AVX-512 (SOFTGL_SIMD=avx2): the one-pixel-at-a-time
# loops where the eight-lane spans would run
add_test(NAME TexturedPath.avx2-spans COMMAND softgl_part2_tests --gtest_filter=TexturedPath.*)
set_tests_properties(TexturedPath.avx2-spans PROPERTIES LABELS pipeline ENVIRONMENT "SOFTGL_SIMD=avx2")

# Part 3 (raster position, bitmaps, pixel path, accumulation, selection and
# feedback, evaluators, buffer objects, queries): its own executable.
add_executable(softgl_part3_tests
  backend.cpp
  image_compare.cpp
  gl_api_part3.cpp
  part3_test.cpp
  part3_scenes_test.cpp
  pixel_pack_test.cpp)
target_include_directories(softgl_part3_tests PRIVATE ${CMAKE_SOURCE_DIR}/pipeline/src
                           ${CMAKE_BINARY_DIR}/pipeline/generated)
target_compile_definitions(softgl_part3_tests PRIVATE
  GL_GLEXT_PROTOTYPES=1
  SOFTGL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SOFTGL_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# the API model (gltape_format's api::functions(), with each function's
# feature) for the coverage test
target_link_libraries(softgl_part3_tests PRIVATE softgl_core gltape_format GTest::gtest_main PNG::PNG ${CMAKE_DL_LIBS})
target_link_libraries(softgl_part3_tests PRIVATE gltape_warnings)
target_include_directories(softgl_part3_tests PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(softgl_part3_tests gltape_api_gen)
target_link_options(softgl_part3_tests PRIVATE -Wl,--exclude-libs,ALL)
gtest_discover_tests(softgl_part3_tests PROPERTIES LABELS pipeline DISCOVERY_TIMEOUT 60)
