# `vlp decode`: firmware frames (UART byte stream or candump log) -> the
# impact rows (host/rows), as `vlp replay` prints them. vlp_decode is the library, vlp_decode_command the subcommand.
add_library(vlp_decode STATIC frame_tracker.cpp window_rows.cpp stream_decode.cpp candump.cpp)
target_include_directories(vlp_decode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_decode PUBLIC vlp_rows vlp_core vlp_common)

add_library(vlp_decode_command OBJECT command.cpp)
vlp_add_command(vlp_decode_command)
target_link_libraries(vlp_decode_command PUBLIC vlp_decode vlp_common)

# libFuzzer target for the frame decoders (built only with VLP_BUILD_FUZZERS).
vlp_add_fuzzer(decode_fuzzer SOURCES fuzz_decoder.cpp LIBS vlp_decode)
vlp_add_fuzzer(stream_decode_fuzzer SOURCES fuzz_stream_decoder.cpp LIBS vlp_decode)
