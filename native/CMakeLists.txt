# One library target per layer of the architecture; a layer links only the layers above it.

# core: errors, atomic and checked files, module files, runtime (threads), tensor checks, the
# strict JSON field reader every config uses.
add_library(hitmm_core STATIC
  core/runtime.cpp
  core/atomic_file.cpp
  core/checked_file.cpp
  core/module_file.cpp
  core/tensor_checks.cpp
  core/json_fields.cpp
  core/parallel.cpp
  core/text_lines.cpp
  core/utf8.cpp
)
target_include_directories(hitmm_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hitmm_core PUBLIC torch nlohmann_json::nlohmann_json)
# One precompiled <torch/torch.h> for every library (about 0.6 GB each: one per library filled a
# CI machine's disk); the libraries share their flags, their extra definitions do not touch torch.
target_precompile_headers(hitmm_core PRIVATE <torch/torch.h>)

# motion: skeleton, rotations, kinematics, 262-d features, normaliser, Interaction, io.
add_library(hitmm_motion STATIC
  motion/skeleton.cpp
  motion/rotations.cpp
  motion/kinematics.cpp
  motion/features.cpp
  motion/root_relative.cpp
  motion/normalizer.cpp
  motion/interaction.cpp
  motion/interaction_io.cpp
  motion/bvh_read.cpp
  motion/bvh_write.cpp
  motion/npy.cpp
)
target_link_libraries(hitmm_motion PUBLIC hitmm_core)
target_precompile_headers(hitmm_motion PRIVATE <ATen/ATen.h>)

# data: InterHuman-format io, procedural generator, CMU BVH-pair import.
include(data/synth/sources.cmake)
add_library(hitmm_data STATIC
  data/cmu_pair.cpp
  data/interhuman_files.cpp
  data/interhuman_dataset.cpp
  data/augment.cpp
  data/batches.cpp
  data/action_specs.cpp
  data/contact_specs.cpp
  data/interaction_accuracy.cpp
  ${HITMM_SYNTH_SOURCES}
)
target_link_libraries(hitmm_data PUBLIC hitmm_motion)
target_precompile_headers(hitmm_data REUSE_FROM hitmm_motion)

# text: caption tokenizer and vocabulary, text encoders.
include(text/sources.cmake)
add_library(hitmm_text STATIC ${HITMM_TEXT_SOURCES})
target_link_libraries(hitmm_text PUBLIC hitmm_core)
target_precompile_headers(hitmm_text REUSE_FROM hitmm_core)

# tokenizer: the single-person RVQ-VAE shared by both persons.
include(tokenizer/sources.cmake)
add_library(hitmm_tokenizer STATIC ${HITMM_TOKENIZER_SOURCES})
target_link_libraries(hitmm_tokenizer PUBLIC hitmm_motion)
target_precompile_headers(hitmm_tokenizer REUSE_FROM hitmm_core)

# model: crossover merge/split, identity-aware PE, TMT, TRT, length estimator.
include(model/sources.cmake)
add_library(hitmm_model STATIC ${HITMM_MODEL_SOURCES})
target_link_libraries(hitmm_model PUBLIC hitmm_tokenizer hitmm_text PRIVATE nlohmann_json::nlohmann_json)
target_precompile_headers(hitmm_model REUSE_FROM hitmm_core)

# sample: the mask and residual samplers, editing, the model folder and the Pipeline.
add_library(hitmm_sample STATIC
  sample/token_sampling.cpp
  sample/mask_sampler.cpp
  sample/residual_sampler.cpp
  sample/edit_blend.cpp
  sample/edit_roles.cpp
  sample/stance.cpp
  sample/approach.cpp
  sample/edit_approach.cpp
  sample/sequence.cpp
  sample/model_dir.cpp
  sample/pipeline.cpp
  sample/contact_detection.cpp
  sample/contact_refinement.cpp
  sample/refine_body.cpp
  sample/random_model.cpp
)
target_link_libraries(hitmm_sample PUBLIC hitmm_model hitmm_motion PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(hitmm_sample PRIVATE
  HITMM_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/models/default")
target_precompile_headers(hitmm_sample REUSE_FROM hitmm_core)

# train: one trainer per stage, schedules, checkpoints.
add_library(hitmm_train STATIC
  train/progress.cpp
  train/lr_schedule.cpp
  train/training_loop.cpp
  train/training_state.cpp
  train/tokenizer_eval.cpp
  train/tokenizer_trainer.cpp
  train/training_benchmark.cpp
  train/train_data.cpp
  train/token_dataset.cpp
  train/generator_trainer.cpp
  train/distributed.cpp
)
target_link_libraries(hitmm_train PUBLIC hitmm_data hitmm_sample PRIVATE nlohmann_json::nlohmann_json)
# c10d's Gloo process group (libtorch's own distributed engine; Gloo's headers from libgloo-dev).
set_source_files_properties(train/distributed.cpp PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO SKIP_PRECOMPILE_HEADERS ON)
target_precompile_headers(hitmm_train REUSE_FROM hitmm_core)

# eval: the evaluator, the metrics, `hitmm eval`, and the generation benchmark.
add_library(hitmm_eval STATIC
  eval/evaluator.cpp
  eval/evaluator_trainer.cpp
  eval/metrics.cpp
  eval/physical_metrics.cpp
  eval/evaluation.cpp
  eval/evaluation_reconstruction.cpp
  eval/evaluation_editing.cpp
  eval/evaluation_edit_accuracy.cpp
  eval/evaluation_sequences.cpp
  eval/evaluation_report.cpp
  eval/contact_benchmark.cpp
  eval/modifier_benchmark.cpp
  eval/reading_benchmark.cpp
  eval/reconstruction_contacts.cpp
  eval/sequence_benchmark.cpp
  eval/generation_benchmark.cpp
)
target_link_libraries(hitmm_eval PUBLIC hitmm_data hitmm_sample hitmm_train PRIVATE nlohmann_json::nlohmann_json)
target_precompile_headers(hitmm_eval REUSE_FROM hitmm_core)

# The hitmm command.
add_executable(hitmm
  cli/main.cpp
  cli/convert_command.cpp
  cli/synth_command.cpp
  cli/data_command.cpp
  cli/train_command.cpp
  cli/bench_command.cpp
  cli/bench_refine.cpp
  cli/bench_modifiers.cpp
  cli/bench_readings.cpp
  cli/bench_summary.cpp
  cli/generate_command.cpp
  cli/info_command.cpp
  cli/eval_command.cpp
  cli/export_command.cpp
  cli/blender_process.cpp
)
target_link_libraries(hitmm PRIVATE hitmm_data hitmm_sample hitmm_train hitmm_eval CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(hitmm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# hitmm export runs this script in Blender, with the built Python package on PYTHONPATH.
if(HITMM_BUILD_PYTHON)
  set(hitmm_export_python_dir ${HITMM_PYTHON_DIR})
endif()
target_compile_definitions(hitmm PRIVATE
  HITMM_EXPORT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/blender_export.py"
  HITMM_PYTHON_PACKAGE_DIR="${hitmm_export_python_dir}")
