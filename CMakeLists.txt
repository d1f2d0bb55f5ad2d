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

if(VLP_BUILD_HOST)
  enable_testing()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Ceres REQUIRED)
  find_package(GTest REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(tomlplusplus REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
  include(GoogleTest)
  add_subdirectory(host)
  add_subdirectory(tests)
endif()

if(VLP_BUILD_FIRMWARE)
  add_subdirectory(firmware)
endif()
