# vlp_firmware_cases(KIND RUNNER TOOLS_DIR [VLP])
#   KIND host | qemu, RUNNER the host-board program or the QEMU ELF, TOOLS_DIR
#   where make_capture, reference_replay and vlp-decode are; VLP a `vlp` that
#   may have `replay` (then it is the reference).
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
  set(three "1000000 65536 11 50000:0.30:-0.20 70000:-0.50:0.10 90000:0.05:0.60")
  set(three_cfg "fs=1000000 window=1000 emitter=1:50000 emitter=2:70000 emitter=3:90000 psd_mm=9.0")
  set(eight "1000000 65536 12 50000:0.1:0.1 60000:-0.2:0.3 70000:0.3:-0.4 80000:-0.4:-0.1 90000:0.5:0.2 100000:-0.6:0.0 110000:0.7:-0.7 120000:0.0:0.8")
  set(eight_cfg "taper=0.25 fs=1000000 window=2048 emitter=1:50000 emitter=2:60000 emitter=3:70000 emitter=4:80000 emitter=5:90000 emitter=6:100000 emitter=7:110000 emitter=8:120000 psd_mm=9.0")
  set(lab "100000 40960 13 6000:0.2:0.2 8000:-0.3:0.1 10000:0.1:-0.5")
  set(lab_cfg "taper=0 fs=100000 window=4096 emitter=11:6000 emitter=12:8000 emitter=13:10000 psd_x_mm=9.0 psd_y_mm=9.0 adc_bits=12")
  # An odd window: chunk positions go odd, the MCU kernel's unaligned path.
  set(odd_cfg "fs=1000000 window=999 emitter=1:50000 emitter=2:70000 emitter=3:90000 psd_mm=9.0")
  # A 9-bit ADC's rails (-256, 255) inside the capture's range (-410..485): both clip.
  set(clip_cfg "fs=1000000 window=1000 emitter=1:50000 emitter=2:70000 emitter=3:90000 psd_mm=9.0 adc_bits=9")
  set(names iq_three goertzel_three iq_eight goertzel_eight iq_lab goertzel_lab iq_odd_window iq_clipped
      goertzel_clipped overrun_iq overrun_goertzel)
  set(captures three three eight eight lab lab three three three three three)
  set(r "dma_rate_percent=${exact_rate}")
  set(configs "method=iq ${r} ${three_cfg}" "method=goertzel ${r} ${three_cfg}" "method=iq ${r} ${eight_cfg}"
      "method=goertzel ${r} ${eight_cfg}" "method=iq ${r} ${lab_cfg}" "method=goertzel ${r} ${lab_cfg}"
      "method=iq ${r} ${odd_cfg}"
      "method=iq ${r} ${clip_cfg}" "method=goertzel ${r} ${clip_cfg}"
      "method=iq dma_rate_percent=${overrun_rate} ${three_cfg}"
      "method=goertzel dma_rate_percent=${overrun_rate} ${three_cfg}")
  set(expects same same same same same same same same same overrun overrun)
  if(kind STREQUAL "host")
    list(APPEND names dropped_frames_and_can_classic dropped_frames_and_can_fd)
    list(APPEND captures three eight)
    list(APPEND configs "method=iq link_bytes_per_block=40 can=classic ${three_cfg}"
                        "method=goertzel link_bytes_per_block=40 can=fd ${eight_cfg}")
    list(APPEND expects dropped dropped)
  endif()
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
    endif()
    if(expect STREQUAL "dropped")
      set(extra --candump --dbc ${PROJECT_SOURCE_DIR}/firmware/can/vlp.dbc)
    endif()
    add_test(NAME firmware_${kind}_${name}
             COMMAND /usr/bin/python3 ${case} --tools ${tools} --work ${CMAKE_CURRENT_BINARY_DIR}/fw_${kind}_${name}
                     --capture "${${cap}}" --config "${cfg}" ${run_arg} ${vlp_arg} --expect ${expect} ${extra})
  endforeach()
endfunction()
