# Host programs the firmware tests drive (also built, as an external project,
# by the cross builds, whose own compiler makes only ARM code).
set(_fw_tests ${CMAKE_CURRENT_LIST_DIR})
add_executable(make_capture ${_fw_tests}/make_capture.cpp)
add_executable(reference_replay ${_fw_tests}/reference_replay.cpp)
target_link_libraries(reference_replay PRIVATE vlp_firmware_config vlp_rows)
# The `vlp` command with only its decode subcommand (others may be mid-edit).
add_executable(vlp_decode_tool ${_fw_tests}/../../host/cli/main.cpp)
set_target_properties(vlp_decode_tool PROPERTIES OUTPUT_NAME vlp-decode)
target_link_libraries(vlp_decode_tool PRIVATE vlp_common vlp_decode_command)
