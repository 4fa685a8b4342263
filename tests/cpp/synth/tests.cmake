# Tests of the procedural generator (data layer).
add_executable(hitmm_synth_tests
  cpp/synth/synth_test_support.cpp
  cpp/synth/test_synth_clips.cpp
  cpp/synth/test_synth_physics.cpp
  cpp/synth/test_synth_dataset.cpp
  cpp/synth/test_synth_modifiers.cpp
)
target_link_libraries(hitmm_synth_tests PRIVATE hitmm_data GTest::gtest_main)
target_compile_definitions(hitmm_synth_tests PRIVATE HITMM_TEST_DATA_DIR="${HITMM_TEST_DATA_DIR}")
target_precompile_headers(hitmm_synth_tests REUSE_FROM hitmm_motion_tests)
gtest_discover_tests(hitmm_synth_tests DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "HITMM_NUM_THREADS=2")
