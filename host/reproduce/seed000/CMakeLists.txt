# Reproduction of the multiple-access paper (seed000): Tables 2, 4, A1-A7 and
# the MAI/PIC study, computed with host/sim and host/cdma.
find_package(Threads REQUIRED)
add_library(vlp_reproduce_seed000 OBJECT experiments.cpp tables.cpp commands.cpp)
target_link_libraries(vlp_reproduce_seed000 PUBLIC vlp_common vlp_sim vlp_cdma Threads::Threads)
target_compile_definitions(vlp_reproduce_seed000 PRIVATE
  VLP_SEED000_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_seed000.py"
  VLP_SHARED_DIR_DEFAULT="${VLP_SHARED_DIR}")
