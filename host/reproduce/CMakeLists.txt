# `vlp reproduce <name>`: each paper's reproductions live in their own folder
# (seed000/: multiple-access paper, seed002/: optical-boundaries paper,
# seed003/: weak-calibration paper) as OBJECT
# libraries vlp_reproduce_<folder> that register into
# vlp/common/reproduction_registry.h. OBJECT libraries pass their objects only
# to a direct dependent, so host/cli links each of them into `vlp` itself.
add_library(vlp_reproduce_command OBJECT command.cpp)
target_link_libraries(vlp_reproduce_command PUBLIC vlp_common)
# The papers' tables as CSV (shared/reference, beside the repository).
if(DEFINED VLP_SHARED_DIR)
  set(VLP_REFERENCE_DIR "${VLP_SHARED_DIR}/reference")
else()
  set(VLP_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared/reference")
endif()
foreach(part IN ITEMS seed000 seed002 seed003)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
