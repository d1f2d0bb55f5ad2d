# Firmware tests in the host build: the app's pieces (gtest) and whole runs of
# the host-board firmware on generated captures, compared field for field with
# the host replay of the same capture (tests/firmware/fw_case.py).
vlp_add_gtest(firmware_app_tests SOURCES app_config_test.cpp wav_header_test.cpp
              LIBS vlp_firmware_config)
target_compile_definitions(firmware_app_tests PRIVATE VLP_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
include(${CMAKE_CURRENT_SOURCE_DIR}/tools.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cases.cmake)
# With host/replay built, `vlp replay` is the reference; until then
# reference_replay (the same Receiver::Process call replay makes).
set(_vlp "")
if(TARGET vlp_replay_command)
  set(_vlp $<TARGET_FILE:vlp>)
endif()
vlp_firmware_cases(host $<TARGET_FILE:vlp_firmware_host> $<TARGET_FILE_DIR:make_capture> "${_vlp}")

# `vlp decode` on bad input: one line naming the file, exit status 2.
add_test(NAME firmware_decode_cli_missing_file
         COMMAND sh -c "$<TARGET_FILE:vlp_decode_tool> decode ${CMAKE_CURRENT_BINARY_DIR}/no-such-stream.bin 2>&1; echo status=$?")
set_tests_properties(firmware_decode_cli_missing_file PROPERTIES
  PASS_REGULAR_EXPRESSION "vlp: error: [^\n]*no-such-stream.bin: cannot open: No such file or directory\nstatus=2")
add_test(NAME firmware_decode_cli_garbage
         COMMAND sh -c "printf 'garbage\\000\\001\\002\\000' > ${CMAKE_CURRENT_BINARY_DIR}/garbage.bin && $<TARGET_FILE:vlp_decode_tool> decode ${CMAKE_CURRENT_BINARY_DIR}/garbage.bin 2>&1; echo status=$?")
set_tests_properties(firmware_decode_cli_garbage PROPERTIES
  PASS_REGULAR_EXPRESSION "garbage.bin: 2 frames rejected[^\n]*\nstatus=2")
