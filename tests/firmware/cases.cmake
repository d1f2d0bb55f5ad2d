# vlp_firmware_cases(KIND RUNNER TOOLS_DIR [VLP])
#   KIND host | qemu, RUNNER the host-board program or the QEMU ELF, TOOLS_DIR
#   where make_capture, reference_replay and vlp-decode are; VLP a `vlp` that
#   may have `replay` (then it is the reference).
include(${CMAKE_CURRENT_LIST_DIR}/case_data.cmake)

function(vlp_firmware_cases kind runner tools)
  set(vlp_arg "")
  if(ARGC GREATER 3 AND NOT "${ARGV3}" STREQUAL "")
    set(vlp_arg --vlp ${ARGV3})
  endif()
  if(kind STREQUAL "host")
    set(run_arg --host ${runner})
    set(overrun_rate 300)       # 3 blocks per wait, the ring holds 2
    set(exact_rate 100)
  else()
    set(run_arg --qemu ${runner})
    set(overrun_rate 2000)      # DMA at 20x fs: the loop cannot follow
    # The exactness cases must not overrun: DMA at 1/10 of fs (virtual time
    # is free with -icount sleep=off). Real-time load: tools/bench-firmware.
    set(exact_rate 10)
  endif()
  set(case ${CMAKE_CURRENT_SOURCE_DIR}/fw_case.py)
  if(NOT EXISTS ${case})
    set(case ${VLP_FW_TESTS_DIR}/fw_case.py)
  endif()
  set(names iq_three goertzel_three iq_eight goertzel_eight iq_lab goertzel_lab iq_odd_window iq_clipped
      goertzel_clipped overrun_iq overrun_goertzel iq_thresholds iq_faults goertzel_faults)
  set(captures three three eight eight lab lab three three three three three three faults faults)
  set(r "dma_rate_percent=${exact_rate}")
  set(configs "method=iq ${r} ${vlp_fw_three_cfg}" "method=goertzel ${r} ${vlp_fw_three_cfg}" "method=iq ${r} ${vlp_fw_eight_cfg}"
      "method=goertzel ${r} ${vlp_fw_eight_cfg}" "method=iq ${r} ${vlp_fw_lab_cfg}" "method=goertzel ${r} ${vlp_fw_lab_cfg}"
      "method=iq ${r} ${vlp_fw_odd_cfg}"
      "method=iq ${r} ${vlp_fw_clip_cfg}" "method=goertzel ${r} ${vlp_fw_clip_cfg}"
      "method=iq dma_rate_percent=${overrun_rate} ${vlp_fw_three_cfg}"
      "method=goertzel dma_rate_percent=${overrun_rate} ${vlp_fw_three_cfg}"
      "method=iq ${r} ${vlp_fw_threshold_cfg}"
      "method=iq ${r} ${vlp_fw_faults_cfg}" "method=goertzel ${r} ${vlp_fw_faults_cfg}")
  set(expects same same same same same same same same same overrun overrun same same same)
  if(kind STREQUAL "host")
    list(APPEND names dropped_frames_and_can_classic dropped_frames_and_can_fd)
    list(APPEND captures three eight)
    list(APPEND configs "method=iq link_bytes_per_block=40 can=classic ${vlp_fw_three_cfg}"
                        "method=goertzel link_bytes_per_block=40 can=fd ${vlp_fw_eight_cfg}")
    list(APPEND expects dropped dropped)
  endif()
  list(TRANSFORM captures PREPEND vlp_fw_)  # case_data.cmake's names
  list(LENGTH names n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    list(GET names ${i} name)
    list(GET captures ${i} cap)
    list(GET configs ${i} cfg)
    list(GET expects ${i} expect)
    set(extra "")
    if(name MATCHES "clipped")
      set(extra --clip-bits 9)
    elseif(name MATCHES "thresholds")
      set(extra --low-signal-mixed)
    elseif(name MATCHES "faults")
      set(extra ${vlp_fw_faults_flagged})
    endif()
    if(kind STREQUAL "host")
      # The host board has CAN: every case also writes a candump log (iq
      # classic, goertzel FD), decoded by `vlp decode --candump` and by
      # cantools with the DBC, strictly (tests/firmware/dbc_check.py).
      if(NOT cfg MATCHES "can=")
        if(cfg MATCHES "method=goertzel")
          string(APPEND cfg " can=fd")
        else()
          string(APPEND cfg " can=classic")
        endif()
      endif()
      set(extra ${extra} --candump --dbc ${PROJECT_SOURCE_DIR}/firmware/can/vlp.dbc
                --dbc-python ${PROJECT_SOURCE_DIR}/.venv/bin/python)
    endif()
    add_test(NAME firmware_${kind}_${name}
             COMMAND /usr/bin/python3 ${case} --tools ${tools} --work ${CMAKE_CURRENT_BINARY_DIR}/fw_${kind}_${name}
                     --capture "${${cap}}" --config "${cfg}" ${run_arg} ${vlp_arg} --expect ${expect} ${extra})
  endforeach()
endfunction()
