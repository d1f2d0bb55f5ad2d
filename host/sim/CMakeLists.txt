# Simulation: scenario (TOML) -> PSD anode signals (WAV) + ground truth.
add_library(vlp_sim gaussian_noise.cpp noise_level.cpp adc.cpp emitter.cpp channel.cpp scenario.cpp simulator.cpp)
target_include_directories(vlp_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_sim PUBLIC cxx_std_17)
target_link_libraries(vlp_sim PUBLIC vlp_common vlp_config vlp_geometry vlp_optics vlp_cdma vlp_reference)

# `vlp simulate`: needs the WAV writer of host/capture, and the calib.toml
# writer of host/calib (a later module: named here, resolved at generation).
if(TARGET vlp_capture AND (NOT VLP_ONLY_MODULES OR "calib" IN_LIST VLP_ONLY_MODULES))
  add_library(vlp_simulate_command OBJECT simulate_command.cpp)
  vlp_add_command(vlp_simulate_command)
  target_link_libraries(vlp_simulate_command PUBLIC vlp_sim vlp_capture vlp_calib vlp_common)
endif()

vlp_add_fuzzer(scenario_fuzzer SOURCES fuzz/scenario_fuzzer.cpp LIBS vlp_sim vlp_fuzz_support)
