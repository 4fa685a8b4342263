#include "hitmm/sample/random_model.h"

#include <filesystem>

#include <torch/torch.h>

#include "hitmm/model/stage_files.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/normalizer.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/text/builtin_text_encoder.h"
#include "hitmm/tokenizer/quantizer.h"
#include "hitmm/tokenizer/tokenizer_checkpoint.h"

namespace hitmm {

namespace fs = std::filesystem;

RandomModelSpec named_random_model(const std::string& config) {
  RandomModelSpec s;
  s.tokenizer = TokenizerConfig::named(config);
  s.tmt = TmtConfig::named(config);
  s.trt = TrtConfig::named(config);
  if (config == "paper") {
    s.text_width = 512;
    s.text_heads = 8;
  }
  return s;
}

void write_random_model(const std::string& dir, RandomModelSpec s) {
  fs::create_directories(dir);
  auto path = [&](const char* f) { return (fs::path(dir) / f).string(); };
  torch::manual_seed(s.seed);
  RvqVae tokenizer(s.tokenizer);
  Normalizer normalizer(torch::zeros({n_feature_dims}), torch::ones({n_feature_dims}) * 0.1);
  auto gen = seeded_generator(s.seed);
  tokenizer->forward(torch::randn({8, 32, n_feature_dims}), normalizer.mean(), normalizer.std(), gen);
  tokenizer->eval();
  save_tokenizer(path("tokenizer.ckpt"), tokenizer, normalizer.to_json());

  auto vocabulary = Vocabulary::build({"one person waves and the other waves back",
                                       "two people shake hands", "a person pushes the other"});
  TextEncoderConfig text;
  text.vocab_size = vocabulary.size();
  text.width = s.text_width;
  text.n_layers = s.text_layers;
  text.n_heads = s.text_heads;
  text.ffn_width = 4 * s.text_width;
  BuiltinTextEncoder(vocabulary, text, s.seed).save(path("text_encoder.pt"));

  const auto& q = s.tokenizer.quantizer;
  s.tmt.n_codes = q.n_codes;
  s.tmt.cond_dim = s.text_width;
  save_tmt(path("tmt.ckpt"), Tmt(s.tmt));
  s.trt.n_codes = q.n_codes;
  s.trt.n_quantizers = q.n_layers;
  s.trt.cond_dim = s.text_width;
  save_trt(path("trt.ckpt"), Trt(s.trt));
  LengthEstimatorConfig length;
  length.cond_dim = s.text_width;
  save_length_estimator(path("length.ckpt"), LengthEstimator(length));
  PlacementConfig placement;
  placement.cond_dim = s.text_width;
  placement.inputs = "path";
  save_placement_estimator(path("placement.ckpt"), PlacementEstimator(placement));
  write_manifest(dir, "builtin", R"({"note": "random weights, for timing and tests only"})");
}

}  // namespace hitmm
