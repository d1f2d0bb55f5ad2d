cmake_minimum_required(VERSION 3.25)
project(vlp VERSION 0.1.0 LANGUAGES C CXX)

# One tree, two worlds: the host (tools, replay, simulation, calibration, tests)
# and the microcontroller firmware. Both compile the freestanding core in include/vlp.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(CMAKE_CROSSCOMPILING)
  set(VLP_HOST_DEFAULT OFF)
else()
  set(VLP_HOST_DEFAULT ON)
endif()
option(VLP_BUILD_HOST "Build the host toolkit and tests" ${VLP_HOST_DEFAULT})
option(VLP_BUILD_FIRMWARE "Build the firmware for VLP_BOARD (host board in host builds)" ON)
option(VLP_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
set(VLP_BOARD "host" CACHE STRING "Firmware board: host, mps2_an386, stm32g474")

# Float results must match between host and MCU bit for bit: no fused multiply-add.
add_compile_options(-ffp-contract=off -Wall -Wextra)

# The freestanding receiver core: headers only, no heap, no exceptions, no RTTI.
add_library(vlp_core INTERFACE)
target_include_directories(vlp_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_core INTERFACE cxx_std_17)

# libFuzzer targets: vlp_add_fuzzer(name SOURCES ... LIBS ...) puts them in
# <build>/fuzz/ and under the `fuzzers` target (tools/run-tests runs each).
if(VLP_BUILD_FUZZERS)
  add_custom_target(fuzzers)
endif()
function(vlp_add_fuzzer name)
  if(NOT VLP_BUILD_FUZZERS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # Undefined behaviour is a finding, as in host-asan: it stops the run.
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(fuzzers ${name})
endfunction()

# ctest runs the host tests and, in cross builds, the board's QEMU tests.
enable_testing()

# Read-only data of `vlp` (the papers' reference tables, the reproductions'
# scripts): installed to <prefix>/share/vlp/<subdir>, and staged at build time
# to <build>/share/vlp/<subdir> beside <build>/bin/vlp, so the built and the
# installed command find it the same way (vlp/common/data_dir.h).
# vlp_add_data(<subdir> FILE...) declares files; target vlp_data stages all.
include(GNUInstallDirs)
set(VLP_DATA_STAGE ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/vlp)
if(VLP_BUILD_HOST)
  add_custom_target(vlp_data)
endif()
function(vlp_add_data subdir)
  set(staged)
  foreach(file IN LISTS ARGN)
    get_filename_component(name ${file} NAME)
    set(out ${VLP_DATA_STAGE}/${subdir}/${name})
    add_custom_command(OUTPUT ${out} COMMAND ${CMAKE_COMMAND} -E copy ${file} ${out} DEPENDS ${file} VERBATIM)
    list(APPEND staged ${out})
  endforeach()
  list(GET ARGN 0 first)
  get_filename_component(first ${first} NAME)
  string(MAKE_C_IDENTIFIER "vlp_data_${subdir}_${first}" target)
  add_custom_target(${target} DEPENDS ${staged})
  add_dependencies(vlp_data ${target})
  install(FILES ${ARGN} DESTINATION ${CMAKE_INSTALL_DATADIR}/vlp/${subdir})
endfunction()

if(VLP_BUILD_HOST)
  file(GLOB _reference_tables ${CMAKE_CURRENT_SOURCE_DIR}/data/reference/*.csv)
  vlp_add_data(reference ${_reference_tables})
  vlp_add_data(scripts ${CMAKE_CURRENT_SOURCE_DIR}/tools/ga_peer/ga_calibrate.py)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Ceres REQUIRED)
  find_package(GTest REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(tomlplusplus REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
  include(GoogleTest)
  include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/vlp_add_command.cmake)
  add_subdirectory(host)
  add_subdirectory(tests)
endif()

if(VLP_BUILD_FIRMWARE)
  add_subdirectory(firmware)
endif()
