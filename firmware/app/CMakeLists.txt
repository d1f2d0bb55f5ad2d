# The receiver app, the same for every board; the board's executable links it
# with the board's own sources (firmware/app/board.h) and calls FirmwareMain().
add_library(vlp_firmware_config STATIC app_config.cpp)
target_include_directories(vlp_firmware_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vlp_firmware_config PUBLIC vlp_core)

# A kernel set is a target whose compile definitions name its header
# (VLP_BOARD_KERNEL_SET_HEADER) and its vlp::demod::KernelSet type
# (VLP_BOARD_KERNEL_SET). The core's portable set: the host board's, and the
# MCU boards' benchmark peer (tools/bench-firmware).
add_library(vlp_portable_kernels INTERFACE)
target_link_libraries(vlp_portable_kernels INTERFACE vlp_core)
target_compile_definitions(vlp_portable_kernels INTERFACE
  VLP_BOARD_KERNEL_SET_HEADER="vlp/demod/kernel_set.h"
  VLP_BOARD_KERNEL_SET=vlp::demod::PortableKernelSet)

# vlp_add_firmware_app(<name> <kernel set target>): the app built with that
# set. vlp_firmware_app uses the board's (vlp_board_kernels, defined by the
# board's CMakeLists.txt).
function(vlp_add_firmware_app name kernels)
  add_library(${name} STATIC ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/receiver_app.cpp
                             ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/firmware_main.cpp)
  target_link_libraries(${name} PUBLIC vlp_firmware_config PRIVATE ${kernels})
endfunction()
vlp_add_firmware_app(vlp_firmware_app vlp_board_kernels)
