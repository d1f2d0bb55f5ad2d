# Host board: the firmware app as a native program (vlp_firmware_host), fed
# from a WAV capture; part of every host build, so it runs under the sanitizers.
# Its kernel set is the core's portable one.
add_library(vlp_board_kernels INTERFACE)
target_link_libraries(vlp_board_kernels INTERFACE vlp_portable_kernels)
add_executable(vlp_firmware_host host_main.cpp board_host.cpp)
target_link_libraries(vlp_firmware_host PRIVATE vlp_firmware_app)
