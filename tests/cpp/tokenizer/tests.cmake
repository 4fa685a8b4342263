# Tests of the tokenizer layer (RVQ-VAE).
add_executable(hitmm_tokenizer_tests
  cpp/tokenizer/test_tokenizer_config.cpp
  cpp/tokenizer/test_quantizer.cpp
  cpp/tokenizer/test_residual_vq.cpp
  cpp/tokenizer/test_rvq_vae.cpp
  cpp/tokenizer/test_tokenizer_checkpoint.cpp
  cpp/tokenizer/test_tokenizer_benchmark.cpp
)
target_link_libraries(hitmm_tokenizer_tests PRIVATE hitmm_tokenizer GTest::gtest_main)
target_compile_definitions(hitmm_tokenizer_tests PRIVATE HITMM_TEST_DATA_DIR="${HITMM_TEST_DATA_DIR}")
target_precompile_headers(hitmm_tokenizer_tests REUSE_FROM hitmm_text_tests)  # one torch PCH for the tests
gtest_discover_tests(hitmm_tokenizer_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
