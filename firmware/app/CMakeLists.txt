# The receiver app, the same for every board; the board's executable links it
# with the board's own sources (firmware/app/board.h) and calls FirmwareMain().
add_library(vlp_firmware_config STATIC app_config.cpp)
target_include_directories(vlp_firmware_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vlp_firmware_config PUBLIC vlp_core)

# The board picks the IQ mix kernel (its board_mix_kernel.h): VLP_BOARD_INCLUDE.
if(NOT VLP_BOARD_INCLUDE)
  set(VLP_BOARD_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/../boards/host)
endif()
add_library(vlp_firmware_app STATIC receiver_app.cpp firmware_main.cpp)
target_include_directories(vlp_firmware_app PRIVATE ${VLP_BOARD_INCLUDE})
target_link_libraries(vlp_firmware_app PUBLIC vlp_firmware_config)

# On the MCU boards, the same app with the portable kernels of the core
# (firmware/boards/host/board_mix_kernel.h): tools/bench-firmware's peer.
if(VLP_BOARD_INCLUDE MATCHES "cortex_m$")
  add_library(vlp_firmware_app_portable STATIC receiver_app.cpp firmware_main.cpp)
  target_include_directories(vlp_firmware_app_portable PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../boards/host)
  target_link_libraries(vlp_firmware_app_portable PUBLIC vlp_firmware_config)
endif()
