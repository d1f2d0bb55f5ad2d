# receiver.toml <-> vlp::config::ReceiverParams (include/vlp/config), and the
# replay's view of it.
add_library(vlp_config STATIC receiver_toml.cpp receiver_config.cpp)
target_include_directories(vlp_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_config PUBLIC vlp_core vlp_common)

# `vlp config`: config words <-> receiver.toml.
add_library(vlp_config_command OBJECT command.cpp)
target_link_libraries(vlp_config_command PUBLIC vlp_config vlp_common)
vlp_add_command(vlp_config_command)

vlp_add_fuzzer(receiver_config_fuzzer SOURCES fuzz/receiver_config_fuzzer.cpp LIBS vlp_config)
