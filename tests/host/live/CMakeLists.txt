vlp_add_gtest(live_tests SOURCES live_test_data.cpp live_pipeline_test.cpp sources_test.cpp
              LIBS vlp_live util)
if(TARGET vlp_gpiod)
  vlp_add_gtest(live_board_tests SOURCES board_test.cpp LIBS vlp_gpiod)
endif()

# Through the `vlp` executable (needs decode, locate, live and board in it).
if(TARGET vlp AND TARGET vlp_live_command AND TARGET vlp_board_command AND TARGET vlp_decode_command AND TARGET vlp_locate_command)
  vlp_add_gtest(live_cli_tests SOURCES live_test_data.cpp cli_test.cpp LIBS vlp_live)
  target_compile_definitions(live_cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>")
  add_dependencies(live_cli_tests vlp)
endif()
