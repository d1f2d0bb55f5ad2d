# Small host helpers every module may use: errors, the subcommand registry,
# the CSV table reader of the toolkit's own files.
add_library(vlp_common STATIC csv_table.cpp)
target_include_directories(vlp_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_common PUBLIC cxx_std_17)
target_link_libraries(vlp_common PUBLIC CLI11::CLI11)

# For the libFuzzer targets of the modules whose parsers read a path.
add_library(vlp_fuzz_support INTERFACE)
target_include_directories(vlp_fuzz_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
