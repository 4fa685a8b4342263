# Tests of the motion layer (skeleton, rotations, kinematics, features, Interaction, BVH/NPY io).
add_executable(hitmm_motion_tests
  cpp/motion/test_rotations.cpp
  cpp/motion/test_kinematics.cpp
  cpp/motion/test_features.cpp
  cpp/motion/test_root_relative.cpp
  cpp/motion/test_interaction.cpp
  cpp/motion/test_bvh.cpp
  cpp/motion/test_npy.cpp
  cpp/motion/test_corrupt_inputs.cpp
  cpp/motion/test_hostile_inputs.cpp
)
target_link_libraries(hitmm_motion_tests PRIVATE hitmm_data GTest::gtest_main)
target_compile_definitions(hitmm_motion_tests PRIVATE HITMM_TEST_DATA_DIR="${HITMM_TEST_DATA_DIR}")
target_precompile_headers(hitmm_motion_tests PRIVATE <ATen/ATen.h> <gtest/gtest.h>)
gtest_discover_tests(hitmm_motion_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
