# Tests of the eval layer (the evaluator, the metrics, physical metrics, `hitmm eval`).
add_executable(hitmm_eval_tests
  cpp/eval/test_metrics.cpp
  cpp/eval/test_physical_metrics.cpp
  cpp/eval/test_evaluator.cpp
  cpp/eval/test_evaluation.cpp
  cpp/eval/test_contact_benchmark.cpp
  cpp/eval/test_modifier_benchmark.cpp
  cpp/eval/test_reading_benchmark.cpp
)
target_link_libraries(hitmm_eval_tests PRIVATE hitmm_eval GTest::gtest_main)
target_compile_definitions(hitmm_eval_tests PRIVATE HITMM_TEST_DATA_DIR="${HITMM_TEST_DATA_DIR}")
target_precompile_headers(hitmm_eval_tests REUSE_FROM hitmm_text_tests)  # one torch PCH for the tests
gtest_discover_tests(hitmm_eval_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
