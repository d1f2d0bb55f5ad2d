# Tests mirror the source tree: tests/core/<module> for include/vlp/<module>,
# tests/host/<module> for host/<module>, tests/firmware for firmware/.
# VM_ONLY: gtest patterns (Suite.Test) that need the kernel VM's devices
# (vcan, gpio-sim): left out of this host's ctest, where they could only
# skip; tests/kernel runs the whole binary in the VM, where a skip fails.
function(vlp_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;VM_ONLY" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} vlp_test_support GTest::gtest GTest::gtest_main)
  # Test binaries are not bin/vlp: point them at the staged data (data_dir.h).
  add_dependencies(${name} vlp_data)
  set(_filter "")
  if(ARG_VM_ONLY)
    list(JOIN ARG_VM_ONLY ":" _patterns)
    set(_filter TEST_FILTER "-${_patterns}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 ${_filter} PROPERTIES ENVIRONMENT "VLP_DATA_DIR=${VLP_DATA_STAGE}")
endfunction()

add_subdirectory(support)

file(GLOB _test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/* ${CMAKE_CURRENT_SOURCE_DIR}/host/*
     ${CMAKE_CURRENT_SOURCE_DIR}/firmware ${CMAKE_CURRENT_SOURCE_DIR}/install ${CMAKE_CURRENT_SOURCE_DIR}/tools)
list(SORT _test_dirs)
foreach(dir IN LISTS _test_dirs)
  get_filename_component(_name ${dir} NAME)
  get_filename_component(_parent ${dir} DIRECTORY)
  get_filename_component(_parent ${_parent} NAME)
  if(VLP_ONLY_MODULES AND _parent STREQUAL "host" AND NOT _name IN_LIST VLP_ONLY_MODULES)
    continue()
  endif()
  if(_name STREQUAL "firmware" AND (NOT VLP_BUILD_FIRMWARE OR (VLP_ONLY_MODULES AND NOT "firmware" IN_LIST VLP_ONLY_MODULES)))
    continue()
  endif()
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Against a real Linux kernel in a VM (label kernel; host builds without sanitizers).
if(NOT VLP_ONLY_MODULES)
  add_subdirectory(kernel)
endif()
