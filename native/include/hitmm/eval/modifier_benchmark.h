// `hitmm bench modifiers`: does a model obey the modifiers its prompts ask for (slowly / quickly,
// big / small, shyly / happily / angrily, with the left / right hand or leg, twice / three times,
// from far away / up close)? Each clip of a split gets one interaction per seed, generated from its
// first caption with the length the model estimates (so "slowly" may lengthen the clip), and the
// modifier checks of `hitmm data modifiers` (modifier_bench.h) are run on the generated motions and,
// beside them, on the data's own clips. Not a test: it prints and records.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hitmm/data/modifier_bench.h"
#include "hitmm/sample/mask_sampler.h"

namespace hitmm {

struct ModifierBenchmarkOptions {
  std::string model_dir;         // empty = the bundled model
  std::string data;              // a folder with kinds.tsv (e.g. `hitmm synth`'s output)
  std::string split = "test";    // train, val, test, test_phrasing (its held-out captions) or all
  int64_t max_clips = -1;        // the split's first clips (-1: all)
  std::vector<uint64_t> seeds{0};
  SamplingOptions sampling;
  bool refine = true;            // the Pipeline's contact refinement
  bool wordnet = true;           // unknown words read through WordNet

  void validate() const;         // InvalidArgument naming the field (the split: read_split)
};

struct ModifierBenchmark {
  int64_t clips = 0, generations = 0;
  std::string captions;                     // the caption folder read (annots or annots_phrasing)
  std::vector<ModifierCheck> data, generated;  // one check per modifier, in the same order
};

// progress(done, total) after each generation.
ModifierBenchmark benchmark_modifiers(const ModifierBenchmarkOptions& options,
                                      const std::function<void(int64_t, int64_t)>& progress = {});
// One markdown table: each modifier's measure, the data's and the model's score, and the rule.
std::string format_modifier_benchmark(const ModifierBenchmark& result);
std::string modifier_benchmark_json(const ModifierBenchmark& result);

}  // namespace hitmm
