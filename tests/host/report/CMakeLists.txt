# vlp_report: inputs (both fixes-CSV forms), docs/report.md against RequiredColumns(), SVG and PNG.
vlp_add_gtest(report_tests SOURCES report_test.cpp LIBS vlp_report vlp_sim)
target_compile_definitions(report_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/rows)

# `vlp report` end to end: each refusal, the plots per inputs, the PNGs, and
# Debian's chromium (headless) loading the page.
if(TARGET vlp_report_command AND TARGET vlp)
  vlp_add_gtest(report_cli_tests SOURCES cli_test.cpp LIBS vlp_report vlp_sim)
  target_compile_definitions(report_cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>" VLP_CHROMIUM="/usr/bin/chromium")
  add_dependencies(report_cli_tests vlp)
endif()
