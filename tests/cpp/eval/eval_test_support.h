// Shared by the eval tests: a small procedural dataset (4 kinds), made once per test process, and
// a tiny evaluator configuration.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

#include "hitmm/data/synth.h"
#include "hitmm/eval/evaluator.h"

namespace hitmm::test {

inline std::string eval_dataset() {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("hitmm_eval_data_" + std::to_string(::getpid()));
  if (!fs::exists(root / "test.txt")) {
    SynthOptions o;
    o.clips = 60;
    o.seed = 11;
    o.kinds = {"wave", "push", "hug", "bow"};
    write_synth_dataset(root.string(), o);
  }
  return root.string();
}

inline EvaluatorConfig tiny_evaluator_config() {
  EvaluatorConfig c;
  c.width = 32;
  c.word_dims = 16;
  c.embed_dims = 16;
  return c;
}

}  // namespace hitmm::test
