vlp_add_gtest(config_tests SOURCES receiver_config_test.cpp receiver_params_round_trip_test.cpp receiver_toml_doc_test.cpp LIBS vlp_config)
target_compile_definitions(config_tests PRIVATE VLP_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")

# `vlp config` through the executable.
if(TARGET vlp_config_command)
  vlp_add_gtest(config_cli_tests SOURCES config_cli_test.cpp LIBS vlp_config)
  target_compile_definitions(config_cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>")
  add_dependencies(config_cli_tests vlp)
endif()
