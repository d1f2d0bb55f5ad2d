# The Cortex-M4F boards' kernel set (include/vlp/boards/cortex_m/kernel_set.h),
# for the boards that add this folder (mps2_an386, stm32g474): the target
# vlp_board_kernels, which the firmware app compiles its banks with
# (firmware/app/CMakeLists.txt: VLP_BOARD_KERNEL_SET and its header).
add_library(vlp_board_kernels STATIC smlald_mix_kernel.cpp dsp_front_end.cpp smmlar_resonate_rotate_kernel.cpp)
target_include_directories(vlp_board_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_board_kernels PUBLIC vlp_core)
target_compile_definitions(vlp_board_kernels INTERFACE
  VLP_BOARD_KERNEL_SET_HEADER="vlp/boards/cortex_m/kernel_set.h"
  VLP_BOARD_KERNEL_SET=vlp::boards::cortex_m::KernelSet)
