// A tiny, randomly initialised model folder for the sample-layer tests: every stage present and
// consistent, small enough that a generate call takes milliseconds.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

#include <torch/torch.h>

#include "hitmm/model/stage_files.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/tokenizer/quantizer.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"

namespace hitmm::test {

struct TinySizes {
  int64_t codes = 32;
  int64_t layers = 3;
  int64_t width = 16;
};

inline std::string make_tiny_model(const std::string& name, const TinySizes& s = {}) {
  namespace fs = std::filesystem;
  // One folder per process: ctest runs test processes in parallel.
  const fs::path dir = fs::temp_directory_path() / ("hitmm_tiny_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  torch::manual_seed(3);
  TokenizerConfig tc;
  tc.conv.width = s.width;
  tc.conv.depth = 1;
  tc.quantizer.n_layers = s.layers;
  tc.quantizer.n_codes = s.codes;
  tc.quantizer.code_dim = s.width;
  RvqVae tokenizer(tc);
  Normalizer normalizer(torch::zeros({262}), torch::ones({262}) * 0.1);
  // One training forward initialises the codebooks from the latents (else every code is zero).
  auto gen = seeded_generator(3);
  tokenizer->forward(torch::randn({8, 32, 262}), normalizer.mean(), normalizer.std(), gen);
  tokenizer->eval();
  save_tokenizer((dir / "tokenizer.ckpt").string(), tokenizer, normalizer.to_json());

  auto vocabulary = Vocabulary::build({"one person waves and the other waves back",
                                       "two people shake hands", "a person pushes the other"});
  TextEncoderConfig text_config;
  text_config.vocab_size = vocabulary.size();
  text_config.width = s.width;
  text_config.n_layers = 1;
  text_config.n_heads = 2;
  text_config.ffn_width = 32;
  BuiltinTextEncoder(vocabulary, text_config, 5).save((dir / "text_encoder.pt").string());

  TmtConfig tmt;
  tmt.latent = 32;
  tmt.layers = 1;
  tmt.heads = 2;
  tmt.ff = 64;
  tmt.n_codes = s.codes;
  tmt.cond_dim = s.width;
  save_tmt((dir / "tmt.ckpt").string(), Tmt(tmt));
  TrtConfig trt;
  trt.latent = 32;
  trt.layers = 1;
  trt.heads = 2;
  trt.ff = 64;
  trt.n_codes = s.codes;
  trt.n_quantizers = s.layers;
  trt.cond_dim = s.width;
  save_trt((dir / "trt.ckpt").string(), Trt(trt));
  LengthEstimatorConfig length;
  length.cond_dim = s.width;
  length.hidden = 16;
  save_length_estimator((dir / "length.ckpt").string(), LengthEstimator(length));
  PlacementConfig placement;
  placement.cond_dim = s.width;
  placement.hidden = 16;
  save_placement_estimator((dir / "placement.ckpt").string(), PlacementEstimator(placement));
  write_manifest(dir.string(), "builtin", R"({"note": "tiny random test model"})");
  return dir.string();
}

}  // namespace hitmm::test
