vlp_add_gtest(kernels_tests
              SOURCES mix_kernel_test.cpp resonate_rotate_kernel_test.cpp front_end_test.cpp bank_equivalence_test.cpp
                      kernel_selection_test.cpp
              LIBS vlp_kernels vlp_core)
# replay end to end with each kernel set (links the whole replay stack).
if(TARGET vlp_replay)
  vlp_add_gtest(kernels_replay_tests SOURCES replay_kernel_test.cpp LIBS vlp_replay vlp_kernels)
  target_compile_definitions(kernels_replay_tests PRIVATE VLP_REPLAY_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/replay")
endif()
