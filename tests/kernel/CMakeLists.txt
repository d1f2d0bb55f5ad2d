# tests/kernel: `vlp live` (SocketCAN) and `vlp board` (libgpiod) against a
# real Linux kernel: Debian's, booted under qemu-system-x86_64 (TCG) with a
# busybox initramfs, vcan and an out-of-tree gpio-sim module (run_vm.sh).
# One VM run (the fixture) executes every case; each case is then its own
# ctest test (label kernel) reading the console log. Nothing is skipped: a
# missing package fails the fixture, and so every case.
if(CMAKE_CROSSCOMPILING OR CMAKE_CXX_FLAGS MATCHES "sanitize" OR NOT TARGET vlp OR NOT TARGET live_board_tests
   OR NOT TARGET vlp_live_command OR NOT TARGET vlp_board_command)
  return()
endif()

add_executable(make_kernel_data make_kernel_data.cpp ${PROJECT_SOURCE_DIR}/tests/host/live/live_test_data.cpp)
target_include_directories(make_kernel_data PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/live)
target_link_libraries(make_kernel_data PRIVATE vlp_live vlp_test_support GTest::gtest)
add_executable(gpio_sim_probe gpio_sim_probe.cpp)
target_link_libraries(gpio_sim_probe PRIVATE vlp_decode)

set(_vm ${CMAKE_CURRENT_BINARY_DIR}/vm)
add_test(NAME kernel.vm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_vm.sh ${CMAKE_BINARY_DIR}/kernel-cache ${_vm}
                 $<TARGET_FILE:vlp> $<TARGET_FILE:live_tests> $<TARGET_FILE:live_board_tests>
                 $<TARGET_FILE:gpio_sim_probe> $<TARGET_FILE:make_kernel_data> ${PROJECT_SOURCE_DIR}/.venv)
set_tests_properties(kernel.vm PROPERTIES LABELS kernel FIXTURES_SETUP kernel_vm TIMEOUT 1200 RUN_SERIAL TRUE)

set(_cases gtest.live_tests gtest.live_board_tests
    gtest.SocketCanSource.VcanRoundTripThroughThePipeline gtest.SocketCanSource.LoopbackIsNotACanInterface
    python_can_dbc capture_stamp_epoch capture_stamp_arrival interface_down interface_deleted max_windows duration signal_INT signal_TERM receive_queue_overflow
    board_reset_active_low board_sync_period board_busy_line board_missing_line)
foreach(kind classic fd)
  foreach(variant "" _dropped _duplicated _foreign _broken _midstream)
    list(APPEND _cases replay_${kind}${variant})
  endforeach()
endforeach()
foreach(c IN LISTS _cases)
  add_test(NAME kernel.${c} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_case.sh ${_vm}/console.log ${c})
  set_tests_properties(kernel.${c} PROPERTIES LABELS kernel FIXTURES_REQUIRED kernel_vm)
endforeach()
