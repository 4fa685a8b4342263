# Sources of the model layer (crossover merge/split, identity-aware PE, TMT, TRT, length estimator).
set(HITMM_MODEL_SOURCES
  model/crossover.cpp
  model/identity_pe.cpp
  model/adaln_block.cpp
  model/interactive_attention.cpp
  model/tmt_config.cpp
  model/masking.cpp
  model/transition_splice.cpp
  model/cfg.cpp
  model/tmt.cpp
  model/trt.cpp
  model/length_estimator.cpp
  model/placement_estimator.cpp
  model/stage_files.cpp
)
