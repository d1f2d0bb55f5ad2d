# NUCLEO-G474RE board: vlp_firmware.elf with a map file, a size report
# (flash, RAM) and a worst-case stack report (-fstack-usage call graph);
# `cmake --build --preset fw-stm32g474 --target flash` programs it with openocd.
enable_language(C)
set(_cortex_m ${CMAKE_CURRENT_SOURCE_DIR}/../cortex_m)
set(VLP_STM32_CONFIG
    "method=iq fs=1000000 window=10000 emitter=1:50000 emitter=2:70000 emitter=3:90000 psd_mm=9.0 adc_bits=12 can=fd"
    CACHE STRING "The board's run configuration (firmware/app/app_config.h keys)")
configure_file(stm32_run_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/stm32_run_config.h @ONLY)

add_executable(vlp_firmware board_stm32g474.cpp vectors.cpp ${_cortex_m}/startup.cpp
               ${_cortex_m}/smlald_mix_kernel.cpp
               ${_cortex_m}/split_channel_stats.cpp
               ${_cortex_m}/smlal_resonator_kernel.cpp)
set_target_properties(vlp_firmware PROPERTIES SUFFIX .elf)
target_include_directories(vlp_firmware PRIVATE ${_cortex_m} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(vlp_firmware PRIVATE vlp_firmware_app)
set(_map ${CMAKE_CURRENT_BINARY_DIR}/vlp_firmware.map)
target_link_options(vlp_firmware PRIVATE
  -T${CMAKE_CURRENT_SOURCE_DIR}/stm32g474.ld -L${_cortex_m} -Wl,-Map=${_map})
set_property(TARGET vlp_firmware APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/stm32g474.ld ${_cortex_m}/cortex_m_sections.ld)

# Every object of the image records its frames and calls for the stack report.
foreach(t vlp_firmware vlp_firmware_app vlp_firmware_config)
  target_compile_options(${t} PRIVATE -fstack-usage -fcallgraph-info=su)
endforeach()

set(_report ${CMAKE_CURRENT_SOURCE_DIR}/firmware_report.py)
set(_report_args --elf $<TARGET_FILE:vlp_firmware> --map ${_map} --size ${CMAKE_SIZE}
    --objects ${CMAKE_BINARY_DIR}/firmware --flash-bytes 524288 --ram-bytes 98304 --stack-bytes 8192
    --roots ResetContinue DMA1_Channel2_IRQHandler USART2_IRQHandler DefaultHandler
    --indirect-targets SendWindow SendCanFrame _GLOBAL__sub_I)
add_custom_command(TARGET vlp_firmware POST_BUILD
  COMMAND /usr/bin/python3 ${_report} ${_report_args} --out ${CMAKE_CURRENT_BINARY_DIR}/firmware_report.txt
  COMMENT "Size and worst-case stack report: firmware/boards/stm32g474/firmware_report.txt")

find_program(OPENOCD openocd)
add_custom_target(flash
  COMMAND ${OPENOCD} -f interface/stlink.cfg -f target/stm32g4x.cfg
          -c "program $<TARGET_FILE:vlp_firmware> verify reset exit"
  DEPENDS vlp_firmware
  COMMENT "Flashing NUCLEO-G474RE through its ST-LINK (openocd)"
  USES_TERMINAL)

# ctest --preset fw-stm32g474: the image fits and its stack bound holds.
add_test(NAME firmware_stm32g474_fits_flash_ram_and_stack
         COMMAND /usr/bin/python3 ${_report} ${_report_args} --check)
