# `vlp replay`: a capture through the firmware's fixed-point receiver (iq,
# goertzel) or the host double methods (fft, bpf, cdma) -> one row per window and
# emitter (host/rows' impact rows).
add_library(vlp_replay STATIC replay.cpp)
target_include_directories(vlp_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_replay PUBLIC vlp_rows vlp_capture vlp_config vlp_dsp vlp_cdma vlp_kernels vlp_core vlp_common)

add_library(vlp_replay_command OBJECT command.cpp)
vlp_add_command(vlp_replay_command)
target_link_libraries(vlp_replay_command PUBLIC vlp_replay)

# Throughput benchmark (tools/bench-replay builds and runs it, Release).
add_executable(vlp_bench_replay EXCLUDE_FROM_ALL bench/bench_replay.cpp)
target_link_libraries(vlp_bench_replay PRIVATE vlp_replay)
