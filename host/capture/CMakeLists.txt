# Capture files: WAV (PCM 16/24/32-bit, 32/64-bit float, EXTENSIBLE, RF64) and raw
# interleaved int16 with a TOML sidecar, from files or pipes; streaming readers, a WAV writer.
add_library(vlp_capture STATIC wav_writer.cpp wav_reader.cpp raw_reader.cpp read_frames.cpp open_capture.cpp
            fd_streambuf.cpp)
target_include_directories(vlp_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_capture PUBLIC vlp_core vlp_common)

# libFuzzer targets (host-fuzz preset; the preset instruments every library).
vlp_add_fuzzer(wav_reader_fuzzer SOURCES fuzz/wav_reader_fuzzer.cpp LIBS vlp_capture vlp_fuzz_support)
vlp_add_fuzzer(raw_reader_fuzzer SOURCES fuzz/raw_reader_fuzzer.cpp LIBS vlp_capture)
