# Firmware: firmware/app is the receiver loop; firmware/boards/<board> is all that differs per board.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
