# Tests of the train layer (trainers, schedules, resumable states).
add_executable(hitmm_train_tests
  cpp/train/test_tokenizer_trainer.cpp
  cpp/train/test_generator_trainer.cpp
  cpp/train/test_distributed.cpp
)
target_link_libraries(hitmm_train_tests PRIVATE hitmm_train GTest::gtest_main)
target_compile_definitions(hitmm_train_tests PRIVATE HITMM_TEST_DATA_DIR="${HITMM_TEST_DATA_DIR}"
                           HITMM_CLI="$<TARGET_FILE:hitmm>")
add_dependencies(hitmm_train_tests hitmm)
target_precompile_headers(hitmm_train_tests REUSE_FROM hitmm_text_tests)  # one torch PCH for the tests
gtest_discover_tests(hitmm_train_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
