# Tests of the sample layer (samplers, editing, the model folder, the Pipeline).
add_executable(hitmm_sample_tests
  cpp/sample/test_samplers.cpp
  cpp/sample/test_pipeline.cpp
  cpp/sample/test_edit_roles.cpp
  cpp/sample/test_pipeline_reading.cpp
  cpp/sample/test_contact_refinement.cpp
  cpp/sample/test_sequence.cpp
  cpp/sample/test_edit_approach.cpp
  cpp/sample/test_hostile_model_dir.cpp
  cpp/sample/test_compute_session.cpp
)
target_link_libraries(hitmm_sample_tests PRIVATE hitmm_sample GTest::gtest_main)
target_precompile_headers(hitmm_sample_tests REUSE_FROM hitmm_text_tests)  # one torch PCH for the tests
gtest_discover_tests(hitmm_sample_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
