# Positioning from impact points (`vlp locate`): closed-form guesses refined
# with ceres::TinySolver, per-impact noise, per-fix covariance, chi^2 fault
# detection and exclusion (Boost.Math's chi-squared quantile, header-only:
# Debian's libboost-dev).
find_package(Boost 1.74 REQUIRED)
add_library(vlp_locate STATIC locate.cpp impacts_file.cpp locate_file.cpp accuracy.cpp locate_flags.cpp
            impact_noise.cpp integrity.cpp)
target_include_directories(vlp_locate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_locate PUBLIC vlp_rows vlp_geometry vlp_optics vlp_calib vlp_frames vlp_common Ceres::ceres Eigen3::Eigen
                      PRIVATE Boost::headers)

add_library(vlp_locate_command OBJECT command.cpp accuracy_command.cpp)
vlp_add_command(vlp_locate_command)
target_link_libraries(vlp_locate_command PUBLIC vlp_locate)

# 2-emitter fix throughput against a full ceres::Solve peer (tools/bench-locate).
add_executable(vlp_bench_locate EXCLUDE_FROM_ALL bench/bench_locate.cpp)
target_link_libraries(vlp_bench_locate PRIVATE vlp_locate Ceres::ceres)

vlp_add_fuzzer(impacts_fuzzer SOURCES fuzz/impacts_fuzzer.cpp LIBS vlp_locate vlp_fuzz_support)
