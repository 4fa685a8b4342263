# Tests of the text layer (caption tokenizer, vocabulary, text encoders).
add_executable(hitmm_text_tests
  cpp/text/test_caption_tokenizer.cpp
  cpp/text/test_vocabulary.cpp
  cpp/text/test_text_encoder.cpp
  cpp/text/test_torchscript_encoder.cpp
)
target_link_libraries(hitmm_text_tests PRIVATE hitmm_text GTest::gtest_main)
target_precompile_headers(hitmm_text_tests PRIVATE <torch/torch.h> <gtest/gtest.h>)
gtest_discover_tests(hitmm_text_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
