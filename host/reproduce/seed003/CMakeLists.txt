# `vlp reproduce seed003`: the weak-calibration paper in simulation.
add_library(vlp_seed003 STATIC scenario.cpp experiment.cpp ga_peer.cpp reproduction.cpp)
target_include_directories(vlp_seed003 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vlp_seed003 PUBLIC vlp_calib vlp_locate vlp_geometry vlp_common)

add_library(vlp_reproduce_seed003 OBJECT command.cpp)
target_link_libraries(vlp_reproduce_seed003 PUBLIC vlp_seed003 vlp_common)
target_compile_definitions(vlp_reproduce_seed003 PRIVATE
  VLP_SEED003_REFERENCE_DIR="${VLP_REFERENCE_DIR}"
  VLP_SEED003_GA_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/../../../tools/ga_peer/ga_calibrate.py"
  VLP_SEED003_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_cdf.py")
