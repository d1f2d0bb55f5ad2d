vlp_add_gtest(live_tests SOURCES live_test_data.cpp live_pipeline_test.cpp sources_test.cpp capture_stamp_test.cpp
              LIBS vlp_live util
              VM_ONLY SocketCanSource.LoopbackIsNotACanInterface SocketCanSource.VcanRoundTripThroughThePipeline)
if(TARGET vlp_gpiod)
  vlp_add_gtest(live_board_tests SOURCES board_test.cpp LIBS vlp_gpiod)
endif()

# Through the `vlp` executable (needs decode, locate, live and board in it).
if(TARGET vlp AND TARGET vlp_live_command AND TARGET vlp_board_command AND TARGET vlp_decode_command AND TARGET vlp_locate_command)
  vlp_add_gtest(live_cli_tests SOURCES live_test_data.cpp cli_test.cpp LIBS vlp_live)
  target_compile_definitions(live_cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>")
  add_dependencies(live_cli_tests vlp)
  vlp_add_gtest(live_cli_output_tests SOURCES live_test_data.cpp cli_output_test.cpp LIBS vlp_live)
  target_compile_definitions(live_cli_output_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>")
  add_dependencies(live_cli_output_tests vlp)
endif()

# `vlp live` (rows to locate in memory) against `vlp replay | vlp locate` on the
# golden capture run through the host-board firmware.
# (firmware/ is configured after tests/: its target is named, not tested for.)
if(TARGET vlp AND TARGET vlp_live_command AND TARGET vlp_replay_command AND TARGET vlp_locate_command
   AND VLP_BUILD_FIRMWARE)
  vlp_add_gtest(live_equals_replay_locate_tests SOURCES live_test_data.cpp live_equals_replay_locate_test.cpp
                LIBS vlp_live)
  target_compile_definitions(live_equals_replay_locate_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>"
    VLP_FIRMWARE_HOST="$<TARGET_FILE:vlp_firmware_host>" VLP_REPLAY_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/replay")
  add_dependencies(live_equals_replay_locate_tests vlp vlp_firmware_host)
endif()
