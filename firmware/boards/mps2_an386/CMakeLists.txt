# QEMU mps2-an386 (Cortex-M4F) board: vlp_firmware.elf, and the fw-qemu tests
# that run it under QEMU against the host replay of the same captures.
enable_language(C)
set(_cortex_m ${CMAKE_CURRENT_SOURCE_DIR}/../cortex_m)
add_subdirectory(${_cortex_m} cortex_m)  # vlp_board_kernels: the Cortex-M4 kernel set
add_executable(vlp_firmware board_mps2.cpp vectors.cpp ${_cortex_m}/startup.cpp)
set_target_properties(vlp_firmware PROPERTIES SUFFIX .elf)
target_include_directories(vlp_firmware PRIVATE ${_cortex_m})
target_link_libraries(vlp_firmware PRIVATE vlp_firmware_app)
target_link_options(vlp_firmware PRIVATE
  -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld -L${_cortex_m}
  -Wl,-Map=$<TARGET_FILE_DIR:vlp_firmware>/vlp_firmware.map)
set_property(TARGET vlp_firmware APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld ${_cortex_m}/cortex_m_sections.ld)
add_custom_command(TARGET vlp_firmware POST_BUILD
  COMMAND ${CMAKE_SIZE} $<TARGET_FILE:vlp_firmware>)

# The same firmware with the core's portable kernels: the benchmark's peer.
vlp_add_firmware_app(vlp_firmware_app_portable vlp_portable_kernels)
add_executable(vlp_firmware_portable board_mps2.cpp vectors.cpp ${_cortex_m}/startup.cpp)
set_target_properties(vlp_firmware_portable PROPERTIES SUFFIX .elf)
target_include_directories(vlp_firmware_portable PRIVATE ${_cortex_m})
target_link_libraries(vlp_firmware_portable PRIVATE vlp_firmware_app_portable)
target_link_options(vlp_firmware_portable PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld -L${_cortex_m})

# The instruction counter's check (tools/bench-firmware).
add_executable(vlp_counter_calibration counter_calibration.cpp board_mps2.cpp vectors.cpp ${_cortex_m}/startup.cpp)
set_target_properties(vlp_counter_calibration PROPERTIES SUFFIX .elf)
target_include_directories(vlp_counter_calibration PRIVATE ${_cortex_m} ${PROJECT_SOURCE_DIR}/firmware/app)
target_link_libraries(vlp_counter_calibration PRIVATE vlp_firmware_config)
target_link_options(vlp_counter_calibration PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld -L${_cortex_m})

# The watchdog's check: a loop that never kicks must end in the NMI (status 3).
add_executable(vlp_watchdog_check watchdog_check.cpp board_mps2.cpp vectors.cpp ${_cortex_m}/startup.cpp)
set_target_properties(vlp_watchdog_check PROPERTIES SUFFIX .elf)
target_include_directories(vlp_watchdog_check PRIVATE ${_cortex_m} ${PROJECT_SOURCE_DIR}/firmware/app)
target_link_libraries(vlp_watchdog_check PRIVATE vlp_firmware_config)
target_link_options(vlp_watchdog_check PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld -L${_cortex_m})

# The assembly kernels against the portable ones, word for word (fw-qemu test).
add_executable(vlp_kernel_check kernel_check.cpp board_mps2.cpp vectors.cpp ${_cortex_m}/startup.cpp)
set_target_properties(vlp_kernel_check PROPERTIES SUFFIX .elf)
target_include_directories(vlp_kernel_check PRIVATE ${_cortex_m} ${PROJECT_SOURCE_DIR}/firmware/app)
target_link_libraries(vlp_kernel_check PRIVATE vlp_firmware_config vlp_board_kernels)
target_link_options(vlp_kernel_check PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld -L${_cortex_m})

# Host programs for the tests, built natively as an external project.
include(ExternalProject)
set(_host_tools ${CMAKE_BINARY_DIR}/host-tools)
ExternalProject_Add(fw_host_tools
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/tests/firmware/host_tools
  BINARY_DIR ${_host_tools}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=cc -DCMAKE_CXX_COMPILER=c++
  BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --parallel 2
  BUILD_ALWAYS ON
  INSTALL_COMMAND "")

# ctest: the same cases as the host build, on QEMU.
enable_testing()
set(VLP_FW_TESTS_DIR ${PROJECT_SOURCE_DIR}/tests/firmware)
include(${VLP_FW_TESTS_DIR}/cases.cmake)
# The reference: `vlp replay` built with the host tools when host/replay exists,
# else reference_replay (the same Receiver::Process call).
set(_vlp "")
if(EXISTS ${PROJECT_SOURCE_DIR}/host/replay/CMakeLists.txt)
  set(_vlp ${_host_tools}/vlp)
endif()
vlp_firmware_cases(qemu $<TARGET_FILE:vlp_firmware> ${_host_tools} "${_vlp}")
add_test(NAME firmware_qemu_watchdog_fires
         COMMAND timeout 60 qemu-system-arm -M mps2-an386 -display none -monitor none -serial null
                 -semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off
                 -kernel $<TARGET_FILE:vlp_watchdog_check>)
set_tests_properties(firmware_qemu_watchdog_fires PROPERTIES
  PASS_REGULAR_EXPRESSION "watchdog expired")
add_test(NAME firmware_qemu_kernels_match_portable
         COMMAND timeout 120 qemu-system-arm -M mps2-an386 -display none -monitor none -serial null
                 -semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off
                 -kernel $<TARGET_FILE:vlp_kernel_check>)
set_tests_properties(firmware_qemu_kernels_match_portable PROPERTIES FAIL_REGULAR_EXPRESSION "MISMATCH")
