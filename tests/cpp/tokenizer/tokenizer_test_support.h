// Helpers of the tokenizer tests: a tiny config and realistic normalised 262-d features made
// from seeded synthetic motions.
#pragma once
#include <ATen/ATen.h>

#include <vector>

#include "../test_support.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/normalizer.h"
#include "hitmm/tokenizer/tokenizer_config.h"

namespace hitmm::test {

// Small enough that a training step takes milliseconds.
inline TokenizerConfig tiny_config() {
  TokenizerConfig c;
  c.name = "tiny";
  c.conv.width = 32;
  c.conv.down_t = 2;
  c.conv.depth = 2;
  c.quantizer.n_layers = 3;
  c.quantizer.n_codes = 32;
  c.quantizer.code_dim = 16;
  return c;
}

// Raw (not normalised) features of n_sequences synthetic motions: [n_sequences, T, 262].
inline at::Tensor raw_features(int64_t n_sequences, int64_t T, uint64_t seed) {
  std::vector<at::Tensor> out;
  for (int64_t i = 0; i < n_sequences; ++i) {
    auto positions = smooth_motion(T + 1, seed + static_cast<uint64_t>(i), 1.0, 0.4 * i);
    auto rotations = rotations_from_positions(positions, offsets_from_positions(positions));
    out.push_back(encode_features(positions, rotations));  // [T, 262]
  }
  return at::stack(out);
}

struct FeatureBatch {
  at::Tensor features;  // [B, T, 262] normalised
  Normalizer normalizer;
};

inline FeatureBatch feature_batch(int64_t n_sequences, int64_t T, uint64_t seed) {
  auto raw = raw_features(n_sequences, T, seed);
  auto normalizer = Normalizer::fit(raw);
  return {normalizer.normalize(raw), normalizer};
}

}  // namespace hitmm::test
