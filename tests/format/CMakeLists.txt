add_executable(format_tests format_roundtrip_test.cpp format_damage_test.cpp format_large_test.cpp api_model_test.cpp
  frames_file_test.cpp format_seek_test.cpp)
target_link_libraries(format_tests PRIVATE gltape_format GTest::gtest_main)
target_link_libraries(format_tests PRIVATE gltape_warnings)
include(GoogleTest)
gtest_discover_tests(format_tests PROPERTIES LABELS format)
