vlp_add_gtest(sim_tests SOURCES models_test.cpp scenario_test.cpp receiver_toml_test.cpp scenario_doc_test.cpp LIBS vlp_sim)
target_compile_definitions(sim_tests PRIVATE VLP_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios" VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                          VLP_SCENARIO_SEEDS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz_seeds/scenario_fuzzer")

# simulate -> replay round trip through the `vlp` command (needs `vlp replay`),
# and the faults (docs/scenario.md "Faults"; the true calibration through `vlp locate`).
if(TARGET vlp_simulate_command AND TARGET vlp_replay_command)
  vlp_add_gtest(sim_round_trip_tests SOURCES round_trip_test.cpp faults_test.cpp LIBS vlp_sim vlp_common)
  target_compile_definitions(sim_round_trip_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>"
                            VLP_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                            VLP_SCENARIO_SEEDS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz_seeds/scenario_fuzzer")
  add_dependencies(sim_round_trip_tests vlp)
endif()
