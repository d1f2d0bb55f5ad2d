# One folder per reproduction, as in host/reproduce/ (without this file none
# of them was built or run).
file(GLOB _reproduction_tests LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _reproduction_tests)
foreach(dir IN LISTS _reproduction_tests)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
