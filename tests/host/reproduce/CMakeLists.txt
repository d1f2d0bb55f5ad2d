# One folder per reproduction, as in host/reproduce/: tests/CMakeLists.txt only
# looks one level under tests/host, so this file adds them.
file(GLOB _reproductions LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _reproductions)
foreach(dir IN LISTS _reproductions)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
