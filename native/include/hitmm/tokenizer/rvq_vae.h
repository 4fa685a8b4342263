// The single-person RVQ-VAE tokenizer, shared by both persons of an interaction.
//
//   features [B, T, 262] (normalised, root-relative form: motion/root_relative.h) --encode--> tokens [B, n, Q] int64, n = ceil(T / 4)
//   tokens   [B, n, Q]                --decode--> features [B, 4n, 262] (normalised)
// (4 = downsampling() = 2^down_t; Q = n_layers(), layer 0 is the base layer.)
//
// Lengths that are not multiples of 4: each sequence is padded at its end to the next multiple of
// 4 by repeating its last real frame, so sequence b gets ceil(lengths[b] / 4) tokens; positions
// past that hold -1 in every layer. decode() always returns 4n frames: the CALLER crops sequence b
// to its own frame count. Token -1 means "layer absent" and decodes as a zero contribution, so a
// sequence may be decoded from its base layer alone.
//
// Weights are initialised by libtorch's global generator (seed it with torch::manual_seed before
// constructing); every later random choice (codebook init, dead-code reset, quantize dropout,
// Gumbel) draws from the at::Generator passed to forward().
//
// Example:
//   auto model = hitmm::RvqVae(hitmm::TokenizerConfig::default_config());
//   auto gen = hitmm::seeded_generator(7);
//   auto out = model->forward(windows, normalizer.mean(), normalizer.std(), gen);   // training
//   out.losses.total.backward();
//   model->eval();
//   auto tokens = model->encode(features, lengths);                 // [B, n, 6]
//   auto recon = model->decode(tokens).narrow(1, 0, T);             // [B, T, 262]
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

#include <cstdint>

#include "hitmm/tokenizer/encoder_decoder.h"
#include "hitmm/tokenizer/residual_vq.h"
#include "hitmm/tokenizer/tokenizer_config.h"
#include "hitmm/tokenizer/tokenizer_losses.h"

namespace hitmm {

struct RvqVaeOutput {
  torch::Tensor reconstruction;  // [B, T, 262] normalised, cropped to the input's T
  torch::Tensor tokens;          // [B, n, Q] int64; -1 past each token length and in dropped layers
  TokenizerLosses losses;
  int64_t n_active_layers = 0;  // layers run this call (quantize dropout)
};

class RvqVaeImpl : public torch::nn::Module {
 public:
  explicit RvqVaeImpl(const TokenizerConfig& config);

  // Training step (mode set by train()/eval()): features [B, T, 262] normalised; mean/std [262]
  // of the normaliser (for the metric losses); lengths [B] int64 in [1, T] or undefined (all T).
  // In training mode the codebooks are updated and quantize dropout applies; n_active_layers in
  // [1, Q] forces the layer count (0 = all, or dropout when training).
  RvqVaeOutput forward(const torch::Tensor& features, const torch::Tensor& mean,
                       const torch::Tensor& std, const at::Generator& generator,
                       const torch::Tensor& lengths = {}, int64_t n_active_layers = 0);

  // features [B, T, 262], lengths [B] int64 in [1, T] (undefined: all T) -> tokens [B, n, Q].
  // Never updates the codebooks; each sequence's tokens do not depend on the rest of the batch.
  torch::Tensor encode(const torch::Tensor& features, const torch::Tensor& lengths = {});
  // tokens [B, n, Q'] int64 in [-1, n_codes), 1 <= Q' <= Q -> features [B, downsampling() * n,
  // 262].
  torch::Tensor decode(const torch::Tensor& tokens);

  const TokenizerConfig& config() const { return config_; }
  int64_t downsampling() const { return config_.downsampling(); }
  int64_t n_layers() const { return config_.quantizer.n_layers; }
  int64_t n_codes() const { return config_.quantizer.n_codes; }
  int64_t token_length(int64_t n_frames) const;  // ceil(n_frames / downsampling())

  // Data-parallel training (quantizer.h, tokenizer_losses.h): every quantizer layer keeps the
  // codebook of the whole batch, and forward's losses are this rank's share of the whole batch's
  // losses (summed over the ranks, they and their gradients are one process's). nullptr: off.
  void set_collectives(std::shared_ptr<CodebookCollectives> collectives);

  Encoder encoder{nullptr};
  ResidualVq quantizer{nullptr};
  Decoder decoder{nullptr};

 private:
  torch::Tensor checked_lengths(const torch::Tensor& features, const torch::Tensor& lengths) const;
  // features [B, T, 262] -> [B, downsampling() * n, 262], each sequence's tail repeating its last
  // real frame.
  torch::Tensor pad_sequences(const torch::Tensor& features, const torch::Tensor& lengths) const;

  TokenizerConfig config_;
  std::shared_ptr<CodebookCollectives> collectives_;
};
TORCH_MODULE(RvqVae);

}  // namespace hitmm
