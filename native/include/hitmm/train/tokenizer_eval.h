// Evaluation of a tokenizer on whole clips: reconstruction MPJPE (mm) of both persons' joint
// positions, and per-layer codebook usage and perplexity.
#pragma once
#include <string>
#include <vector>

#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/motion/normalizer.h"
#include "hitmm/tokenizer/rvq_vae.h"

namespace hitmm {

struct TokenizerEval {
  std::string name;                 // what was evaluated, e.g. "procedural test"
  int64_t n_clips = 0;
  int64_t n_frames = 0;             // feature frames of both persons
  double mpjpe_mm = 0.0;            // mean per-joint position error, millimetres
  double local_mpjpe_mm = 0.0;      // the same with each frame's pelvis X/Z removed (pose alone)
  std::vector<double> usage;        // [Q] fraction of the codes used at least once
  std::vector<double> perplexity;   // [Q] exp(entropy) of the code histogram
  std::string to_json() const;
  std::string summary() const;      // one line
};

// Encodes and decodes every clip (unaugmented; person 2 in person 1's frame) through
// tokenize_motion / detokenize_motion; normalizer is the root-relative one; max_clips < 0: all.
TokenizerEval evaluate_tokenizer(RvqVae& model, const InterHumanDataset& data,
                                 const Normalizer& normalizer, const std::string& name,
                                 int64_t max_clips = -1);

}  // namespace hitmm
