add_library(vlp_common INTERFACE)
target_include_directories(vlp_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_common INTERFACE cxx_std_17)
target_link_libraries(vlp_common INTERFACE CLI11::CLI11)
