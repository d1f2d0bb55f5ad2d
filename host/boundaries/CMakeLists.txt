# Optical boundaries (optical-boundaries paper): which emitters a receiver may
# trust. The link statistics (BER, PDR, Q-factor noise) and the threshold
# angle of an LED's footprint from the Lambertian channel of vlp_optics.
add_library(vlp_boundaries STATIC packet_link.cpp threshold_angle.cpp)
target_include_directories(vlp_boundaries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_boundaries PUBLIC cxx_std_17)
target_link_libraries(vlp_boundaries PUBLIC vlp_optics)

add_library(vlp_boundaries_command OBJECT command.cpp)
vlp_add_command(vlp_boundaries_command)
target_link_libraries(vlp_boundaries_command PUBLIC vlp_boundaries vlp_common)
