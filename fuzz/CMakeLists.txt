# Fuzz targets (libFuzzer). Configure with clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DGLTAPE_FUZZ=ON
# then see fuzz/README.md.
add_executable(fuzz_reader fuzz_reader.cpp)
target_compile_options(fuzz_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_reader PRIVATE gltape_format)
target_link_libraries(fuzz_reader PRIVATE gltape_warnings)
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE gltape_format)
target_link_libraries(fuzz_make_seeds PRIVATE gltape_warnings)
target_link_options(fuzz_make_seeds PRIVATE -fsanitize=address,undefined)
if(TARGET gltape_replay)
  add_executable(fuzz_replay fuzz_replay.cpp)
  target_compile_options(fuzz_replay PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_replay PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_replay PRIVATE gltape_replay)
  target_link_libraries(fuzz_replay PRIVATE gltape_warnings)
endif()
