# Tests mirror the source tree: tests/core/<module> for include/vlp/<module>,
# tests/host/<module> for host/<module>, tests/firmware for firmware/.
function(vlp_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "VLP_SHARED_DIR=${VLP_SHARED_DIR}")
endfunction()

set(VLP_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder with papers and reference tables")

file(GLOB _test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/* ${CMAKE_CURRENT_SOURCE_DIR}/host/* ${CMAKE_CURRENT_SOURCE_DIR}/firmware)
list(SORT _test_dirs)
foreach(dir IN LISTS _test_dirs)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
