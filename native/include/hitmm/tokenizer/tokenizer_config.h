// Hyperparameters of the single-person RVQ-VAE tokenizer, in one nested struct.
//
// features [B, T, 262] (normalised) -> Encoder -> latents [B, T / 2^down_t, code_dim]
//   -> ResidualVq (n_layers codebooks of n_codes x code_dim) -> tokens [B, T / 2^down_t, n_layers]
//   -> Decoder -> features [B, T, 262]
//
// Two named configs: TokenizerConfig::paper() (HiTMM's sizes) and TokenizerConfig::default_config()
// (sized for a 2-core CPU; its measured speed is written beside it in tokenizer_config.cpp).
// Where the paper is silent, MoMask's choice is used (docs/reference-facts.md sections 1-2).
#pragma once
#include <cstdint>
#include <string>

#include "hitmm/motion/root_relative.h"

namespace hitmm {

// Encoder and decoder: convolutions over time.
struct ConvConfig {
  int64_t width = 128;               // channels of every hidden convolution
  int64_t down_t = 2;                // temporal downsampling by 2^down_t (2 -> x4)
  int64_t depth = 3;                 // ResNet1D blocks per stage
  int64_t dilation_growth_rate = 3;  // block i of depth has dilation rate^(depth - 1 - i): 9, 3, 1

  void validate() const;  // InvalidArgument naming the field and its allowed range
};

// Residual vector quantizer with EMA codebooks.
struct QuantizerConfig {
  int64_t n_layers = 6;                // quantizer layers Q = V + 1 (layer 0 is the base layer)
  int64_t n_codes = 512;               // codes per layer
  int64_t code_dim = 128;              // dimension of a code (= the encoder's output channels)
  double ema_decay = 0.99;             // EMA decay of code sums and counts
  double dead_code_threshold = 1.0;    // a code whose EMA count falls below this is reset
  double quantize_dropout_prob = 0.2;  // per training batch: keep only layers 0..k, k ~ U{0..Q-1}
  bool gumbel_sampling = false;        // training code choice: Gumbel-sampled instead of argmin
  double gumbel_temperature = 0.5;     // temperature of the Gumbel choice

  void validate() const;
};

// Loss weights; the terms are defined in tokenizer_losses.h. The four auxiliary terms are L1 in
// units far smaller than the features' (a velocity std is a few mm per frame), so their gradients
// do not shrink as the reconstruction improves and, at weight 0.5, they swamped it: on this CPU's
// 60-minute budget the default config reached 61 mm MPJPE (57 mm of it pose) with 0.5 and 26 mm
// (19 mm pose) with 0.01; at step 500, 0.05 gave 71 mm and the reconstruction alone 52 mm. The
// trajectory term at 0.03 (the others 0.01) took the pelvis drift down: 24.1 mm (19.6 mm pose)
// (bench/results/tokenizer_loss_weights.md).
struct LossConfig {
  double reconstruction = 1.0;  // smooth L1 on normalised features
  double commitment = 0.02;     // beta: MSE(latent, sg(quantized))
  double velocity = 0.01;       // position differences vs ground truth, in velocity-std units
  double foot_contact = 0.01;   // foot joint speed where the ground-truth contact is 1
  double bone_length = 0.01;    // bone lengths vs ground truth, in position-std units
  double trajectory = 0.03;     // integrated pelvis X/Z path vs ground truth, position-std units
  double hands = 0.0;           // wrist positions (relative to the pelvis) vs ground truth, same units

  void validate() const;
};

struct TokenizerConfig {
  std::string name = "default";
  // The form of the features the tokenizer sees (motion/root_relative.h): "root_relative" (where
  // each body stands is integrated from its velocities and placed from a start point) or
  // "anchored" (each pelvis's X/Z in the pair's shared frame is in the tokens).
  std::string space = "root_relative";
  ConvConfig conv;
  QuantizerConfig quantizer;
  LossConfig loss;

  int64_t downsampling() const { return int64_t{1} << conv.down_t; }  // frames per token
  FeatureSpace feature_space() const { return parse_feature_space(space); }
  void validate() const;

  // {"name": ..., "conv": {...}, "quantizer": {...}, "loss": {...}}: every field, always.
  std::string to_json() const;
  // Missing fields keep their defaults; unknown fields, wrong types or out-of-range values are a
  // FormatError naming source_name and the field.
  static TokenizerConfig from_json(const std::string& text, const std::string& source_name);

  static TokenizerConfig paper();           // 6 x 512 codes x 512 dims, width 512, depth 3
  static TokenizerConfig default_config();  // CPU-sized, see tokenizer_config.cpp
  // "paper" or "default"; InvalidArgument listing the names otherwise.
  static TokenizerConfig named(const std::string& name);
};

bool operator==(const TokenizerConfig& a, const TokenizerConfig& b);
inline bool operator!=(const TokenizerConfig& a, const TokenizerConfig& b) { return !(a == b); }

}  // namespace hitmm
