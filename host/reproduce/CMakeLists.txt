# `vlp reproduce <name>`: each paper's reproduction lives in its own folder
# (multiple_access/, optical_boundaries/, weak_calibration/), named for what it
# reproduces, as an OBJECT library that registers its nested subcommands
# (vlp/common/command_registry.h) and links itself into `vlp` (vlp_add_command).
add_library(vlp_reproduce_command OBJECT command.cpp)
vlp_add_command(vlp_reproduce_command)
target_link_libraries(vlp_reproduce_command PUBLIC vlp_common)
file(GLOB _reproductions LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _reproductions)
foreach(dir IN LISTS _reproductions)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
