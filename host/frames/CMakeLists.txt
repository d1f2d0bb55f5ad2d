# Coordinate frames (docs/frames.md): ENU <-> NED, the output frame, the
# sensor's mounting on the body; poses with their covariance through the exact
# Jacobian (ceres::Jet).
add_library(vlp_frames STATIC enu_ned.cpp frames_file.cpp output_frame.cpp)
target_include_directories(vlp_frames PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_frames PUBLIC vlp_geometry vlp_common Ceres::ceres Eigen3::Eigen)
