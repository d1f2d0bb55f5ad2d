# Weak calibration with Ceres (`vlp calibrate`) and the files it reads/writes.
add_library(vlp_calib STATIC calibration_file.cpp site_file.cpp
                             observations_file.cpp weak_calibration.cpp obs_from_replay.cpp)
target_include_directories(vlp_calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_calib PUBLIC vlp_rows vlp_geometry vlp_optics vlp_common Ceres::ceres Eigen3::Eigen)

add_library(vlp_calibrate_command OBJECT command.cpp)
vlp_add_command(vlp_calibrate_command)
target_link_libraries(vlp_calibrate_command PUBLIC vlp_calib)

vlp_add_fuzzer(calib_files_fuzzer SOURCES fuzz/calib_files_fuzzer.cpp LIBS vlp_calib vlp_fuzz_support)
