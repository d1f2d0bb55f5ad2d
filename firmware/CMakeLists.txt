# Firmware: firmware/app is the receiver loop; firmware/boards/<board> is all
# that differs per board (VLP_BOARD: host, mps2_an386, stm32g474).
set(VLP_BOARD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/boards/${VLP_BOARD})
if(NOT EXISTS ${VLP_BOARD_DIR}/CMakeLists.txt)
  message(FATAL_ERROR "VLP_BOARD=${VLP_BOARD}: no firmware/boards/${VLP_BOARD}/CMakeLists.txt")
endif()

# Where the board's board_mix_kernel.h is: its folder, or cortex_m/ for the MCUs.
if(EXISTS ${VLP_BOARD_DIR}/board_mix_kernel.h)
  set(VLP_BOARD_INCLUDE ${VLP_BOARD_DIR})
else()
  set(VLP_BOARD_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/boards/cortex_m)
endif()
add_subdirectory(app)
add_subdirectory(${VLP_BOARD_DIR} boards/${VLP_BOARD})
