// A complete model folder with random weights (codebooks initialised from random latents): for
// timing a config without training it (hitmm bench generate --config paper) and for tests.
#pragma once
#include <string>

#include "hitmm/model/tmt_config.h"
#include "hitmm/tokenizer/tokenizer_config.h"

namespace hitmm {

struct RandomModelSpec {
  TokenizerConfig tokenizer;
  TmtConfig tmt;        // n_codes and cond_dim are set from tokenizer and text_width
  TrtConfig trt;        // n_codes, n_quantizers and cond_dim likewise
  int64_t text_width = 128;
  int64_t text_layers = 2;
  int64_t text_heads = 4;
  uint64_t seed = 1;
};

// "default" or "paper" sizes (the paper's text encoder is CLIP-sized: width 512).
RandomModelSpec named_random_model(const std::string& config);

// Writes every stage file and manifest.json into dir (created).
void write_random_model(const std::string& dir, RandomModelSpec spec);

}  // namespace hitmm
