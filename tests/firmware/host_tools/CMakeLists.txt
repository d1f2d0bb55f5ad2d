# Host tools for the cross builds (fw-qemu): the capture generator, the
# reference replay, `vlp decode` and the host-board firmware, built natively.
cmake_minimum_required(VERSION 3.25)
project(vlp_firmware_host_tools C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-ffp-contract=off -Wall -Wextra)
get_filename_component(VLP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
include(${VLP_ROOT}/cmake/vlp_add_command.cmake)  # the modules' registration lines

add_library(vlp_core INTERFACE)
target_include_directories(vlp_core INTERFACE ${VLP_ROOT}/include)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
add_subdirectory(${VLP_ROOT}/host/common common)

function(vlp_add_fuzzer)
endfunction()

add_subdirectory(${VLP_ROOT}/host/rows rows)
add_subdirectory(${VLP_ROOT}/host/decode decode)
# `vlp replay` (the reference of the fw-qemu tests) and `vlp config` with what they need.
if(EXISTS ${VLP_ROOT}/host/replay/CMakeLists.txt)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
  # The modules replay links, in host/CMakeLists.txt's order (those present).
  foreach(module reference capture config dsp cdma kernels replay)
    if(EXISTS ${VLP_ROOT}/host/${module}/CMakeLists.txt)
      add_subdirectory(${VLP_ROOT}/host/${module} ${module})
    endif()
  endforeach()
  add_executable(vlp_replay_tool ${VLP_ROOT}/host/cli/main.cpp)
  set_target_properties(vlp_replay_tool PROPERTIES OUTPUT_NAME vlp)
  # `vlp config` too: fw_case.py makes receiver.toml from the config words with it.
  target_link_libraries(vlp_replay_tool PRIVATE vlp_common vlp_replay_command vlp_decode_command vlp_config_command)
endif()
add_subdirectory(${VLP_ROOT}/firmware/app app)
add_subdirectory(${VLP_ROOT}/firmware/boards/host board_host)
include(${VLP_ROOT}/tests/firmware/tools.cmake)
