# Small host helpers every module may use: errors, the subcommand registry,
# the CSV table reader and the strict TOML reader of the toolkit's own files, opening inputs and
# outputs without losing data, where the installed data is, and the flag
# checks, progress lines, warning cap and number printing every command shares.
add_library(vlp_common STATIC csv_table.cpp data_dir.cpp input_file.cpp output_file.cpp cli_options.cpp progress.cpp
  warning_cap.cpp number_format.cpp output_table.cpp toml_reader.cpp)
target_include_directories(vlp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_common PUBLIC cxx_std_17)
target_link_libraries(vlp_common PUBLIC CLI11::CLI11 tomlplusplus::tomlplusplus)

# For the libFuzzer targets: inputs as a file (the parsers that read a path)
# or as a pipe (non_seekable_stream.h, also for the capture readers' tests).
add_library(vlp_fuzz_support INTERFACE)
target_include_directories(vlp_fuzz_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
