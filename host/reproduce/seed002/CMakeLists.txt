# `vlp reproduce seed002`: the optical-boundaries paper (Sections 5.1, 5.2).
add_library(vlp_seed002 STATIC proximity_error.cpp reproduction.cpp)
target_include_directories(vlp_seed002 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vlp_seed002 PUBLIC vlp_boundaries vlp_common)

add_library(vlp_reproduce_seed002 OBJECT command.cpp)
target_link_libraries(vlp_reproduce_seed002 PUBLIC vlp_seed002 vlp_common)
target_compile_definitions(vlp_reproduce_seed002 PRIVATE VLP_SEED002_REFERENCE_DIR="${VLP_REFERENCE_DIR}")
