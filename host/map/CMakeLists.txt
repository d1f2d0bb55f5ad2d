# The live map of `vlp live --http [ADDR:]PORT` (docs/live-map.md): an HTTP
# server (cpp-httplib, Debian libcpp-httplib-dev) with one self-contained page,
# web/live.html, compiled into the binary (embed_file.cmake turns it into a
# C++ array in the build tree), and the run as Server-Sent Events.
find_package(PkgConfig REQUIRED)
# Required (tools/install-deps installs it): a missing package must fail the
# build, not drop `vlp live --http` and its browser tests quietly.
if(NOT TARGET vlp_live)
  return()  # a developer's subset build (VLP_ONLY_MODULES) without live
endif()
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(_page ${CMAKE_CURRENT_SOURCE_DIR}/web/live.html)
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/live_html.cpp)
add_custom_command(
  OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${_page} -DOUTPUT=${_embedded} -DSYMBOL=kLiveHtml -DHEADER=live_html.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  DEPENDS ${_page} ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  COMMENT "Embedding host/map/web/live.html")

add_library(vlp_map STATIC map_events.cpp map_server.cpp ${_embedded})
target_include_directories(vlp_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vlp_map PUBLIC vlp_live PRIVATE PkgConfig::HTTPLIB)

# `vlp live --http`: host/live/command.cpp builds the map when this is defined
# (live is read before map, so the map adds itself to the command here).
if(TARGET vlp_live_command)
  target_link_libraries(vlp_live_command PUBLIC vlp_map)
  target_compile_definitions(vlp_live_command PRIVATE VLP_HAVE_MAP=1)
endif()
