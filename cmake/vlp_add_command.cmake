# vlp_add_command(<object-library>): links a module's subcommand into the `vlp`
# executable. The module builds its subcommand (or reproduction) as an OBJECT
# library whose static registrar adds it (vlp/common/command_registry.h), and
# calls this beside add_library: nothing else lists the commands. OBJECT
# libraries pass their objects only to a direct dependent, so `vlp` links each
# one itself; host/cli links the collected list once every module is read.
function(vlp_add_command target)
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "OBJECT_LIBRARY")
    message(FATAL_ERROR "vlp_add_command(${target}): not an OBJECT library (${type}); "
                        "a static library's unreferenced registrar would be dropped by the linker")
  endif()
  set_property(GLOBAL APPEND PROPERTY VLP_COMMAND_LIBRARIES ${target})
endfunction()

# Called by host/cli: links every registered command into `vlp`, deferred to the
# end of the top-level directory so a module read after host/cli still counts.
function(vlp_link_commands executable)
  cmake_language(EVAL CODE "
    cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL _vlp_link_commands_now [[${executable}]])")
endfunction()

function(_vlp_link_commands_now executable)
  get_property(commands GLOBAL PROPERTY VLP_COMMAND_LIBRARIES)
  target_link_libraries(${executable} PRIVATE ${commands})
endfunction()
