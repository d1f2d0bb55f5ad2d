# Firmware: firmware/app is the receiver loop; firmware/boards/<board> is all
# that differs per board (VLP_BOARD: host, mps2_an386, stm32g474), including
# its kernel set: each board's CMakeLists.txt defines (or adds the folder
# that defines) the target vlp_board_kernels the app links.
set(VLP_BOARD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/boards/${VLP_BOARD})
if(NOT EXISTS ${VLP_BOARD_DIR}/CMakeLists.txt)
  message(FATAL_ERROR "VLP_BOARD=${VLP_BOARD}: no firmware/boards/${VLP_BOARD}/CMakeLists.txt")
endif()
add_subdirectory(app)
add_subdirectory(${VLP_BOARD_DIR} boards/${VLP_BOARD})
