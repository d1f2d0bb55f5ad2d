vlp_add_gtest(locate_tests SOURCES locate_test.cpp locate_file_test.cpp input_checks_test.cpp accuracy_test.cpp
              calibration_covariance_test.cpp walls_test.cpp
              integrity_test.cpp LIBS vlp_locate)
find_package(Boost 1.74 REQUIRED)
target_link_libraries(locate_tests PRIVATE Boost::headers)
# docs/fixes-csv.md against FixColumns(), with the rows tests' markdown table reader.
target_compile_definitions(locate_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(locate_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/rows)

# `vlp locate` end to end: its refusals and flags through the executable.
if(TARGET vlp_locate_command AND TARGET vlp)
  vlp_add_gtest(locate_cli_tests SOURCES cli_test.cpp impact_noise_chain_test.cpp LIBS vlp_locate)
  target_compile_definitions(locate_cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>" VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(locate_cli_tests vlp)
endif()
