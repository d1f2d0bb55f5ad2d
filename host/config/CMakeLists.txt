# receiver.toml: the replay's receiver description -> vlp::ReceiverConfig.
add_library(vlp_config STATIC receiver_config.cpp)
target_include_directories(vlp_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_config PUBLIC vlp_core vlp_common PRIVATE tomlplusplus::tomlplusplus)

vlp_add_fuzzer(receiver_config_fuzzer SOURCES fuzz/receiver_config_fuzzer.cpp LIBS vlp_config)
