# `vlp live`: positions computed live from the firmware's frames (SocketCAN,
# serial port, or recorded files). `vlp board`: the board's GPIO lines
# (reset, epoch sync) through libgpiod, kept out of the live pipeline.
# Ctrl-C -> a flag both commands poll.
add_library(vlp_stop_signal STATIC stop_signal.cpp)
target_include_directories(vlp_stop_signal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(vlp_live STATIC
  candump_file_source.cpp uart_file_source.cpp socket_can_source.cpp serial_source.cpp
  capture_stamp.cpp epoch_listener.cpp live_pipeline.cpp live_run.cpp)
target_include_directories(vlp_live PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_live PUBLIC vlp_decode vlp_locate vlp_calib vlp_common)

add_library(vlp_live_command OBJECT command.cpp)
vlp_add_command(vlp_live_command)
target_link_libraries(vlp_live_command PUBLIC vlp_live vlp_stop_signal)

# GPIO: the interface (gpio_lines.h) and board logic need nothing; the
# libgpiod implementation and `vlp board` need libgpiod (Debian libgpiod-dev).
add_library(vlp_board STATIC board_actions.cpp)
target_include_directories(vlp_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_board PUBLIC vlp_common)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBGPIOD IMPORTED_TARGET libgpiod)
if(LIBGPIOD_FOUND)
  add_library(vlp_gpiod STATIC gpiod_lines.cpp)
  target_link_libraries(vlp_gpiod PUBLIC vlp_board PkgConfig::LIBGPIOD)
  add_library(vlp_board_command OBJECT board_command.cpp)
  vlp_add_command(vlp_board_command)
  target_link_libraries(vlp_board_command PUBLIC vlp_gpiod vlp_stop_signal)
  # `vlp live --sync-chip/--sync-line`: the epoch line through libgpiod.
  target_link_libraries(vlp_live_command PUBLIC vlp_gpiod)
  target_compile_definitions(vlp_live_command PRIVATE VLP_HAVE_GPIOD=1)
else()
  message(STATUS "libgpiod not found (apt install libgpiod-dev): `vlp board` is not built")
endif()
