# NUCLEO-G474RE board: vlp_firmware.elf with a map file, a size report
# (flash, RAM) and a worst-case stack report (-fstack-usage call graph);
# `cmake --build --preset fw-stm32g474 --target flash` programs it with openocd.
enable_language(C)
set(_cortex_m ${CMAKE_CURRENT_SOURCE_DIR}/../cortex_m)
set(VLP_STM32_CONFIG
    "method=iq fs=1000000 window=10000 emitter=1:50000 emitter=2:70000 emitter=3:90000 psd_mm=9.0 adc_bits=12 can=fd"
    CACHE STRING "The board's run configuration (firmware/app/app_config.h keys)")
configure_file(stm32_run_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/stm32_run_config.h @ONLY)

add_subdirectory(${_cortex_m} cortex_m)  # vlp_board_kernels: the Cortex-M4 kernel set
add_executable(vlp_firmware board_stm32g474.cpp vectors.cpp ${_cortex_m}/startup.cpp)
set_target_properties(vlp_firmware PROPERTIES SUFFIX .elf)
target_include_directories(vlp_firmware PRIVATE ${_cortex_m} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(vlp_firmware PRIVATE vlp_firmware_app)
set(_map ${CMAKE_CURRENT_BINARY_DIR}/vlp_firmware.map)
target_link_options(vlp_firmware PRIVATE
  -T${CMAKE_CURRENT_SOURCE_DIR}/stm32g474.ld -L${_cortex_m} -Wl,-Map=${_map})
set_property(TARGET vlp_firmware APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/stm32g474.ld ${_cortex_m}/cortex_m_sections.ld)

# Every object of the image records its frames and calls for the stack report.
foreach(t vlp_firmware vlp_firmware_app vlp_firmware_config vlp_board_kernels)
  target_compile_options(${t} PRIVATE -fstack-usage -fcallgraph-info=su)
endforeach()

set(_report ${CMAKE_CURRENT_SOURCE_DIR}/firmware_report.py)
set(_report_args --elf $<TARGET_FILE:vlp_firmware> --map ${_map} --size ${CMAKE_SIZE}
    --objects ${CMAKE_BINARY_DIR}/firmware --flash-bytes 524288 --ram-bytes 98304 --stack-bytes 8192
    --roots ResetContinue DMA1_Channel2_IRQHandler FDCAN1_IT0_IRQHandler USART2_IRQHandler DefaultHandler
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

# The virtual NUCLEO-G474RE (tests/firmware/stm32_virtual, Debian's
# python3-unicorn): the image runs with every register access checked against
# ST's SVD (third_party/svd) and the configuration its registers produce is
# compared with the documented one; flipping a bit that matters must fail.
set(_vboard ${PROJECT_SOURCE_DIR}/tests/firmware/stm32_virtual)
set(_vboard_args --elf $<TARGET_FILE:vlp_firmware> --svd ${PROJECT_SOURCE_DIR}/third_party/svd/STM32G474.svd.xz
    --readme ${PROJECT_SOURCE_DIR}/firmware/README.md --config "${VLP_STM32_CONFIG}")
add_test(NAME firmware_stm32g474_virtual_board_derived_config
         COMMAND /usr/bin/python3 ${_vboard}/derived_config_test.py ${_vboard_args}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/vboard_config)
# Each mutation must fail its own check (the baud rate; the second pair stream).
foreach(flip_check "USART2.CR1.OVER8|FAIL: USART2 [0-9]+ baud" "ADC12_Common.CCR.DUAL|FAIL: [0-9]+ TIM6-triggered conversion pairs")
  string(REPLACE "|" ";" fc "${flip_check}")
  list(GET fc 0 flip)
  list(GET fc 1 expected)
  add_test(NAME firmware_stm32g474_virtual_board_mutation_${flip}
           COMMAND /usr/bin/python3 ${_vboard}/derived_config_test.py ${_vboard_args}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/vboard_flip_${flip} --flip ${flip})
  set_tests_properties(firmware_stm32g474_virtual_board_mutation_${flip} PROPERTIES
    PASS_REGULAR_EXPRESSION "${expected}")
endforeach()
add_test(NAME firmware_stm32g474_virtual_board_svd_rules
         COMMAND /usr/bin/python3 ${_vboard}/svd_check_test.py ${PROJECT_SOURCE_DIR}/third_party/svd/STM32G474.svd.xz)

# The data path, bit-exact: cases of tests/firmware/cases.cmake, each on an
# image built with the case's configuration compiled in, against `vlp replay`
# from the host build (tools/run-tests builds host-release first).
set(VLP_HOST_BUILD ${PROJECT_SOURCE_DIR}/build/host-release CACHE PATH
    "Host build whose vlp and make_capture the virtual-board cases use")
function(vlp_stm32_case_image name config)
  set(VLP_STM32_CONFIG "${config}")
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/case_${name})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/stm32_run_config.h.in ${dir}/stm32_run_config.h @ONLY)
  add_executable(vlp_firmware_${name} board_stm32g474.cpp vectors.cpp ${_cortex_m}/startup.cpp)
  set_target_properties(vlp_firmware_${name} PROPERTIES SUFFIX .elf)
  target_include_directories(vlp_firmware_${name} PRIVATE ${_cortex_m} ${dir})
  target_link_libraries(vlp_firmware_${name} PRIVATE vlp_firmware_app)
  target_link_options(vlp_firmware_${name} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/stm32g474.ld -L${_cortex_m})
endfunction()
# name, capture (make_capture arguments), configuration, expectation: the
# captures and configurations of tests/firmware/cases.cmake.
include(${PROJECT_SOURCE_DIR}/tests/firmware/case_data.cmake)
set(_vboard_cases
  "iq_three|${vlp_fw_three}|method=iq ${vlp_fw_three_cfg}|same"
  "goertzel_three|${vlp_fw_three}|method=goertzel ${vlp_fw_three_cfg}|same"
  "iq_eight|${vlp_fw_eight}|method=iq ${vlp_fw_eight_cfg}|same"
  "iq_lab|${vlp_fw_lab}|method=iq ${vlp_fw_lab_cfg}|same"
  "goertzel_lab|${vlp_fw_lab}|method=goertzel ${vlp_fw_lab_cfg}|same"
  "iq_odd_window|${vlp_fw_three}|method=iq ${vlp_fw_odd_cfg}|same"
  "iq_clipped|${vlp_fw_three}|method=iq ${vlp_fw_clip_cfg}|same"
  # Goertzel clamping most of a window's samples in place costs ~171 cycles
  # per converted sample at 1 MS/s: more than the 170 the G474 has, so it
  # overruns (QEMU's DMA keeps no such time); the untouched rows still agree.
  "goertzel_clipped|${vlp_fw_three}|method=goertzel ${vlp_fw_clip_cfg}|overrun"
  "goertzel_eight|${vlp_fw_eight}|method=goertzel ${vlp_fw_eight_cfg}|overrun"
  # The estimator and thresholds from the words; an off-PSD spot and a dark
  # emitter (flags 16 and 32): equal to `vlp replay`'s, flags included.
  "iq_thresholds|${vlp_fw_three}|method=iq ${vlp_fw_threshold_cfg}|same"
  "iq_faults|${vlp_fw_faults}|method=iq ${vlp_fw_faults_cfg}|same"
  "goertzel_faults|${vlp_fw_faults}|method=goertzel ${vlp_fw_faults_cfg}|same")
# A mutation on the data path: DMA1 channel 2 (the Y pair stream, whose
# HT/TC interrupt completes blocks) without CIRC must fail the comparison.
list(APPEND _vboard_cases "iq_lab_no_circ|${vlp_fw_lab}|method=iq ${vlp_fw_lab_cfg}|same|DMA1.CCR2.CIRC")
foreach(case IN LISTS _vboard_cases)
  string(REPLACE "|" ";" f "${case}")
  list(GET f 0 name)
  list(GET f 1 cap)
  list(GET f 2 cfg)
  list(GET f 3 expect)
  set(extra "")
  list(LENGTH f n)
  if(n GREATER 4)
    list(GET f 4 flip)
    set(extra --flip ${flip})
  endif()
  vlp_stm32_case_image(${name} "${cfg}")
  if(name MATCHES "clipped")
    list(APPEND extra --clip-bits 9)
  endif()
  add_test(NAME firmware_stm32g474_virtual_board_${name}
           COMMAND /usr/bin/python3 ${_vboard}/vboard_case.py --elf $<TARGET_FILE:vlp_firmware_${name}>
                   --svd ${PROJECT_SOURCE_DIR}/third_party/svd/STM32G474.svd.xz --readme ${PROJECT_SOURCE_DIR}/firmware/README.md
                   --vlp ${VLP_HOST_BUILD}/bin/vlp --make-capture ${VLP_HOST_BUILD}/tests/firmware/make_capture
                   --capture "${cap}" --config "${cfg}" --work ${CMAKE_CURRENT_BINARY_DIR}/vboard_${name}
                   --expect ${expect} --dbc ${PROJECT_SOURCE_DIR}/firmware/can/vlp.dbc
                   --dbc-python ${PROJECT_SOURCE_DIR}/.venv/bin/python ${extra})
  if(n GREATER 4)
    set_tests_properties(firmware_stm32g474_virtual_board_${name} PROPERTIES PASS_REGULAR_EXPRESSION
      "FAIL: ([^\n]*decode[^\n]*exited|the board sent windows up to|[^\n]*rows differ|the virtual board sent no window)")
  endif()
endforeach()

# Overrun and load: 8 emitters x 4 channels at fs dividing 170 MHz (the
# board's rule); the highest fs without overrun is printed.
set(_sweep_cfg "method=iq taper=0.25 window=2048 emitter=1:50000 emitter=2:60000 emitter=3:70000 emitter=4:80000 emitter=5:90000 emitter=6:100000 emitter=7:110000 emitter=8:120000 psd_mm=9.0")
set(_sweep_images "")
foreach(fs 1000000 850000 680000 625000 500000)
  vlp_stm32_case_image(eight_fs${fs} "${_sweep_cfg} fs=${fs}")
  list(APPEND _sweep_images ${fs}=$<TARGET_FILE:vlp_firmware_eight_fs${fs}>)
endforeach()
add_test(NAME firmware_stm32g474_virtual_board_eight_emitters_highest_fs
         COMMAND /usr/bin/python3 ${_vboard}/fs_sweep.py --svd ${PROJECT_SOURCE_DIR}/third_party/svd/STM32G474.svd.xz
                 --readme ${PROJECT_SOURCE_DIR}/firmware/README.md --vlp ${VLP_HOST_BUILD}/bin/vlp
                 --make-capture ${VLP_HOST_BUILD}/tests/firmware/make_capture --work ${CMAKE_CURRENT_BINARY_DIR}/vboard_sweep
                 --config "${_sweep_cfg}" ${_sweep_images})
add_test(NAME firmware_stm32g474_virtual_board_watchdog_fires
         COMMAND /usr/bin/python3 ${_vboard}/watchdog_test.py --elf $<TARGET_FILE:vlp_firmware>
                 --svd ${PROJECT_SOURCE_DIR}/third_party/svd/STM32G474.svd.xz --readme ${PROJECT_SOURCE_DIR}/firmware/README.md
                 --work ${CMAKE_CURRENT_BINARY_DIR}/vboard_watchdog)
add_test(NAME firmware_stm32g474_virtual_board_core_exception_frame
         COMMAND /usr/bin/python3 ${_vboard}/core_exception_test.py --work ${CMAKE_CURRENT_BINARY_DIR}/vboard_core)
