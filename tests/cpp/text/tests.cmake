# Tests of the text layer (caption tokenizer, vocabulary, text encoders).
add_executable(hitmm_text_tests
  cpp/text/test_caption_tokenizer.cpp
  cpp/text/test_vocabulary.cpp
  cpp/text/test_text_encoder.cpp
  cpp/text/test_torchscript_encoder.cpp
  cpp/text/test_wordnet.cpp
  cpp/text/test_lexical_front_end.cpp
)
target_link_libraries(hitmm_text_tests PRIVATE hitmm_text GTest::gtest_main nlohmann_json::nlohmann_json)
# The WordNet tests read Debian's wordnet-base (/usr/share/wordnet) and the bundled model's vocabulary.
# Defined on that source alone: the other torch test targets reuse this target's precompiled header,
# which GCC refuses where a macro it was made with is missing.
set_source_files_properties(cpp/text/test_lexical_front_end.cpp PROPERTIES
  COMPILE_DEFINITIONS HITMM_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
target_precompile_headers(hitmm_text_tests PRIVATE <torch/torch.h> <gtest/gtest.h>)
gtest_discover_tests(hitmm_text_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
