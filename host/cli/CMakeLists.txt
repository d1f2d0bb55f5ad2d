# The `vlp` command: one executable; every host module that offers a subcommand
# builds an OBJECT library that registers itself (vlp/common/command_registry.h)
# and names it with vlp_add_command() (cmake/vlp_add_command.cmake): no list here.
add_executable(vlp main.cpp)
# bin/vlp beside share/vlp, in the build tree as when installed (data_dir.h).
set_target_properties(vlp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
add_dependencies(vlp vlp_data)
install(TARGETS vlp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_link_libraries(vlp PRIVATE vlp_common)
vlp_link_commands(vlp)

# `vlp --version`: the project version and the git revision, captured at every
# build into the build tree (never committed).
set(version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/vlp_version.h)
add_custom_target(vlp_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} -DOUT=${version_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${version_header}
  COMMENT "vlp --version: git revision"
  VERBATIM)
add_dependencies(vlp vlp_version_header)
target_include_directories(vlp PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
