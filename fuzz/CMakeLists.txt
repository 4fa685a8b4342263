# libFuzzer targets for the readers of user files (clang; configured by HITMM_SANITIZE with a clang
# compiler, run by scripts/sanitize.sh). Each takes any bytes; anything but a hitmm::Error, or a
# sanitizer report, is a finding.
foreach(target bvh interaction_json manifest npy vocabulary)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_bvh PRIVATE hitmm_motion)
target_link_libraries(fuzz_interaction_json PRIVATE hitmm_motion)
target_link_libraries(fuzz_npy PRIVATE hitmm_motion)
target_link_libraries(fuzz_vocabulary PRIVATE hitmm_text)
target_link_libraries(fuzz_manifest PRIVATE hitmm_sample)
add_custom_target(fuzz_all DEPENDS fuzz_bvh fuzz_interaction_json fuzz_manifest fuzz_npy fuzz_vocabulary)
