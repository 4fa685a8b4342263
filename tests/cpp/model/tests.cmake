# Tests of the model layer (crossover, identity PE, TMT, TRT, masking, CFG, length and placement estimators).
add_executable(hitmm_model_tests
  cpp/model/test_crossover.cpp
  cpp/model/test_identity_pe.cpp
  cpp/model/test_masking.cpp
  cpp/model/test_transition_splice.cpp
  cpp/model/test_cfg.cpp
  cpp/model/test_tmt.cpp
  cpp/model/test_trt.cpp
  cpp/model/test_length_estimator.cpp
  cpp/model/test_placement_estimator.cpp
)
target_link_libraries(hitmm_model_tests PRIVATE hitmm_model GTest::gtest_main)
target_compile_definitions(hitmm_model_tests PRIVATE HITMM_TEST_DATA_DIR="${HITMM_TEST_DATA_DIR}")
target_precompile_headers(hitmm_model_tests REUSE_FROM hitmm_text_tests)  # one torch PCH for the tests
gtest_discover_tests(hitmm_model_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
