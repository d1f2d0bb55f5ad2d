# The `vlp` command: one executable; every host module that offers a subcommand
# builds an OBJECT library vlp_<name>_command that registers itself
# (vlp/common/command_registry.h).
add_executable(vlp main.cpp)
target_link_libraries(vlp PRIVATE vlp_common)
foreach(cmd IN ITEMS simulate replay decode calibrate locate live board boundaries reproduce)
  if(TARGET vlp_${cmd}_command)
    target_link_libraries(vlp PRIVATE vlp_${cmd}_command)
  endif()
endforeach()
foreach(part IN ITEMS seed000 seed002 seed003)
  if(TARGET vlp_reproduce_${part})
    target_link_libraries(vlp PRIVATE vlp_reproduce_${part})
  endif()
endforeach()
