# Host modules: one folder per module, each with its own CMakeLists.txt.
# Modules are listed explicitly, in dependency order.
set(VLP_HOST_MODULES
  common      # small host helpers: errors, CSV writing
  rows        # the integer impact row and its one CSV/JSONL codec
  reference   # double-precision references of the core's algorithms
  capture     # WAV / raw capture readers and writers
  config      # receiver.toml parsing
  dsp         # host-only discrimination: FFT, band-pass + RMS
  kernels     # host SIMD kernels for the fixed-point banks (runtime dispatch)
  geometry    # lens, distortion, PSD and pose models (templated, Ceres-ready)
  optics      # the optical channel: Lambertian gain, a diffuse wall's spots (sim, boundaries, locate)
  frames      # coordinate frames: ENU/NED, output frame, sensor mounting (docs/frames.md)
  sim         # scenario -> capture + truth
  boundaries  # optical boundaries: threshold angle, BER/PDR (which emitters to trust)
  cdma        # Kasami BPSK, correlation, PIC
  replay      # capture -> per-window impact points
  calib       # weak calibration with Ceres
  locate      # positioning from impact points
  decode      # measurement frames (UART/CAN) -> impact rows
  live        # `vlp live` (frames from SocketCAN/serial -> fixes) and `vlp board` (GPIO)
  mavlink     # `vlp live --mavlink`: fixes to an autopilot (MAVLink headers generated from pymavlink)
  map         # the live map of `vlp live --http` (cpp-httplib, Server-Sent Events)
  reproduce   # paper table reproductions
  report      # `vlp report`: the HTML page of a run (cairo plots)
  cli         # the `vlp` command
)
# Developers may build a subset (e.g. -DVLP_ONLY_MODULES="common;reference").
set(VLP_ONLY_MODULES "" CACHE STRING "Build only these host modules (empty: all)")
foreach(module IN LISTS VLP_HOST_MODULES)
  if(VLP_ONLY_MODULES AND NOT module IN_LIST VLP_ONLY_MODULES)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
