# Receiver geometry: pinhole lens + radial distortion (weak-calibration paper,
# eqs. 1-5), misalignment and pose. Header-only templates usable with ceres::Jet.
add_library(vlp_geometry INTERFACE)
target_include_directories(vlp_geometry INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_geometry INTERFACE cxx_std_17)
target_link_libraries(vlp_geometry INTERFACE Eigen3::Eigen)
