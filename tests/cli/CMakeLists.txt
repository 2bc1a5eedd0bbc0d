# End-to-end tests of the gltape command on the committed traces.
add_test(NAME cli_info_dump
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py
          $<TARGET_FILE:gltape> ${PROJECT_SOURCE_DIR}/traces)
set_tests_properties(cli_info_dump PROPERTIES LABELS "cli")
