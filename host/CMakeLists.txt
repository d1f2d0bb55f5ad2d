# Host modules: one folder per module, each with its own CMakeLists.txt.
# Modules are listed explicitly, in dependency order.
set(VLP_HOST_MODULES
  common      # small host helpers: errors, CSV writing
  reference   # double-precision references of the core's algorithms
  capture     # WAV / raw capture readers and writers
  config      # receiver.toml parsing
  dsp         # host-only discrimination: FFT, band-pass + RMS
  geometry    # lens, distortion, PSD and pose models (templated, Ceres-ready)
  sim         # scenario -> capture + truth
  cdma        # Kasami BPSK, correlation, PIC
  replay      # capture -> per-window impact points
  calib       # weak calibration with Ceres
  locate      # positioning from impact points
  reproduce   # paper table reproductions
  cli         # the `vlp` command
)
foreach(module IN LISTS VLP_HOST_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
