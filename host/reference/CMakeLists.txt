# Double-precision references of the core's fixed-point algorithms, for tests
# and accuracy benchmarks. Host only: the core's headers stay freestanding.
add_library(vlp_reference INTERFACE)
target_include_directories(vlp_reference INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_reference INTERFACE vlp_core)
