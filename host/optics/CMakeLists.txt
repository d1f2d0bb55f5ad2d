# The optical channel, one model for the simulator, the optical boundaries and
# locate's reflection correction: Lambertian line-of-sight gain
# (optical-boundaries paper, eq. 1) and a diffuse wall panel's spots through
# the lens model of vlp_geometry, summed on the PSD by eqs. (1)-(2) of
# vlp_reference; the [wall] / [[wall]] TOML codec.
add_library(vlp_optics STATIC wall_reflection.cpp wall_panel_toml.cpp)
target_include_directories(vlp_optics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_optics PUBLIC cxx_std_17)
target_link_libraries(vlp_optics PUBLIC vlp_geometry vlp_reference vlp_common)
