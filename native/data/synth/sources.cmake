# Sources of the procedural two-person generator (part of the data layer).
set(HITMM_SYNTH_SOURCES
  data/synth/synth_curve.cpp
  data/synth/synth_body.cpp
  data/synth/synth_gait.cpp
  data/synth/synth_scene.cpp
  data/synth/synth_kinds_common.cpp
  data/synth/synth_kinds_greetings.cpp
  data/synth/synth_kinds_fight.cpp
  data/synth/synth_kinds_social.cpp
  data/synth/synth_captions.cpp
  data/synth/synth.cpp
  data/synth/synth_dataset.cpp
  data/synth/data_stats.cpp
)
