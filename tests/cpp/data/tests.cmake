# Tests of the data layer: the readers (InterHuman-format dataset, CMU BVH pairs) and the
# interaction-accuracy metric with the contact specs it reads.
add_executable(hitmm_data_tests
  cpp/data/test_cmu_pair.cpp
  cpp/data/test_dataset.cpp
  cpp/data/test_action_specs.cpp
  cpp/data/test_contact_specs.cpp
  cpp/data/test_interaction_accuracy.cpp
)
target_link_libraries(hitmm_data_tests PRIVATE hitmm_data GTest::gtest_main)
target_compile_definitions(hitmm_data_tests PRIVATE HITMM_TEST_DATA_DIR="${HITMM_TEST_DATA_DIR}")
target_precompile_headers(hitmm_data_tests REUSE_FROM hitmm_motion_tests)
gtest_discover_tests(hitmm_data_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
