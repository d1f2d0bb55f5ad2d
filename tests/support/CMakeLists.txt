# Helpers shared by the host tests (linked into every vlp_add_gtest target).
add_library(vlp_test_support STATIC temp_path.cpp run_command.cpp doc_key_table.cpp)
target_include_directories(vlp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vlp_test_support PUBLIC GTest::gtest)
