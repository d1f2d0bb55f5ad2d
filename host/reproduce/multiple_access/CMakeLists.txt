# Reproduction of the multiple-access paper: Tables 2, 4, A1-A7 and the MAI/PIC
# study, computed with host/sim and host/cdma.
find_package(Threads REQUIRED)
add_library(vlp_reproduce_multiple_access_command OBJECT experiments.cpp tables.cpp commands.cpp)
vlp_add_command(vlp_reproduce_multiple_access_command)
target_link_libraries(vlp_reproduce_multiple_access_command PUBLIC vlp_common vlp_sim vlp_cdma Threads::Threads)
vlp_add_data(scripts ${CMAKE_CURRENT_SOURCE_DIR}/plot_multiple_access.py)
