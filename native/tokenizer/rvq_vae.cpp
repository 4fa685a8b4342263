#include "hitmm/tokenizer/rvq_vae.h"

#include <ATen/ATen.h>

#include <set>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

const auto long_options = torch::TensorOptions().dtype(torch::kLong);

torch::Tensor checked_features(const torch::Tensor& features) {
  expect_shape(features, {-1, -1, n_feature_dims}, "features");
  if (features.size(0) < 1 || features.size(1) < 1) {
    throw InvalidArgument("features must hold at least one sequence of one frame, got " +
                          shape_string(features));
  }
  expect_finite(features, "features");
  return features.to(torch::kFloat);
}

}  // namespace

RvqVaeImpl::RvqVaeImpl(const TokenizerConfig& config) : config_(config) {
  config_.validate();
  encoder =
      register_module("encoder", Encoder(config_.conv, n_feature_dims, config_.quantizer.code_dim));
  quantizer = register_module("quantizer", ResidualVq(config_.quantizer));
  decoder =
      register_module("decoder", Decoder(config_.conv, n_feature_dims, config_.quantizer.code_dim));
}

int64_t RvqVaeImpl::token_length(int64_t n_frames) const {
  return (n_frames + downsampling() - 1) / downsampling();
}

torch::Tensor RvqVaeImpl::checked_lengths(const torch::Tensor& features,
                                          const torch::Tensor& lengths) const {
  const int64_t B = features.size(0), T = features.size(1);
  if (!lengths.defined()) return torch::full({B}, T, long_options);
  expect_shape(lengths, {B}, "lengths");
  if (lengths.is_floating_point() || lengths.is_complex()) {
    throw InvalidArgument("lengths must be an integer tensor [" + std::to_string(B) + "]");
  }
  auto out = lengths.to(torch::kLong);
  const int64_t lo = out.min().item<int64_t>(), hi = out.max().item<int64_t>();
  if (lo < 1 || hi > T) {
    throw InvalidArgument("lengths must be in [1, " + std::to_string(T) +
                          "] (the frame count), got [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
  }
  return out;
}

torch::Tensor RvqVaeImpl::pad_sequences(const torch::Tensor& features,
                                        const torch::Tensor& lengths) const {
  const int64_t B = features.size(0);
  const int64_t padded = downsampling() * token_length(features.size(1));
  auto frame = torch::arange(padded, long_options).unsqueeze(0);          // [1, Tp]
  auto source = torch::min(frame, (lengths - 1).unsqueeze(1));            // [B, Tp]
  auto index = source.unsqueeze(-1).expand({B, padded, n_feature_dims});  // [B, Tp, 262]
  return features.gather(1, index);                                       // [B, Tp, 262]
}

RvqVaeOutput RvqVaeImpl::forward(const torch::Tensor& features_in, const torch::Tensor& mean,
                                 const torch::Tensor& std, const at::Generator& generator,
                                 const torch::Tensor& lengths_in, int64_t n_active_layers) {
  auto features = checked_features(features_in);
  auto lengths = checked_lengths(features, lengths_in);
  const int64_t B = features.size(0), T = features.size(1);
  const int64_t n = token_length(T), D = config_.quantizer.code_dim, Q = n_layers();

  auto x = pad_sequences(features, lengths);          // [B, 4n, 262]
  auto z = encoder->forward(x.transpose(1, 2));       // [B, D, n]
  auto rows = z.transpose(1, 2).reshape({B * n, D});  // [B*n, D]

  auto token_lengths = torch::div(lengths + downsampling() - 1, downsampling(), "floor");  // [B]
  auto valid = torch::arange(n, long_options).unsqueeze(0) < token_lengths.unsqueeze(1);   // [B, n]
  auto selected = valid.reshape({-1}).nonzero().squeeze(1);                                // [M]
  auto rvq = quantizer->forward(rows.index_select(0, selected), generator, n_active_layers);
  WeightTotal total;
  if (collectives_) {
    total = [c = collectives_](const torch::Tensor& local) {
      auto t = local.to(torch::kFloat).reshape({1}).clone();
      c->all_reduce_sum(t);
      return t[0];
    };
    auto m = torch::tensor(static_cast<float>(selected.size(0)));
    rvq.commitment = rvq.commitment * (m / total(m));  // this rank's share of the mean over all rows
  }

  auto quantized = torch::zeros({B * n, D}, rows.options()).index_copy(0, selected, rvq.quantized);
  auto tokens = torch::full({B * n, Q}, -1, long_options).index_copy_(0, selected, rvq.indices);

  auto recon = decoder->forward(quantized.reshape({B, n, D}).transpose(1, 2));  // [B, 262, 4n]
  RvqVaeOutput out;
  out.reconstruction = recon.transpose(1, 2).narrow(1, 0, T);  // [B, T, 262]
  out.tokens = tokens.reshape({B, n, Q});
  out.n_active_layers = rvq.n_active_layers;
  auto frame_mask = torch::arange(T, long_options).unsqueeze(0) < lengths.unsqueeze(1);  // [B, T]
  out.losses = tokenizer_losses(out.reconstruction, features, rvq.commitment, mean, std,
                                config_.loss, frame_mask, total, config_.feature_space());
  return out;
}

void RvqVaeImpl::set_collectives(std::shared_ptr<CodebookCollectives> collectives) {
  collectives_ = collectives;
  for (int64_t q = 0; q < n_layers(); ++q) quantizer->layer(q)->set_collectives(collectives);
}

torch::Tensor RvqVaeImpl::encode(const torch::Tensor& features_in,
                                 const torch::Tensor& lengths_in) {
  torch::NoGradGuard no_grad;
  auto features = checked_features(features_in);
  auto lengths = checked_lengths(features, lengths_in);
  const int64_t B = features.size(0), n = token_length(features.size(1));
  const int64_t D = config_.quantizer.code_dim, Q = n_layers();

  auto x = pad_sequences(features, lengths);  // [B, 4n, 262]
  auto token_lengths = torch::div(lengths + downsampling() - 1, downsampling(), "floor");  // [B]
  auto tokens = torch::full({B, n, Q}, -1, long_options);  // [B, n, Q]
  // Sequences of one token length are encoded together, cropped to that length, so that no
  // sequence sees another's padding.
  const auto* lengths_data = token_lengths.data_ptr<int64_t>();
  const std::set<int64_t> distinct(lengths_data, lengths_data + B);
  for (const int64_t L : distinct) {
    auto members = token_lengths.eq(L).nonzero().squeeze(1);                 // [b]
    auto sub = x.index_select(0, members).narrow(1, 0, downsampling() * L);  // [b, 4L, 262]
    auto z = encoder->forward(sub.transpose(1, 2));                          // [b, D, L]
    auto idx = quantizer->quantize(z.transpose(1, 2).reshape({-1, D}));      // [b*L, Q]
    tokens.narrow(1, 0, L).index_copy_(0, members, idx.reshape({members.size(0), L, Q}));
  }
  return tokens;
}

torch::Tensor RvqVaeImpl::decode(const torch::Tensor& tokens) {
  torch::NoGradGuard no_grad;
  if (!tokens.defined() || tokens.dim() != 3 || tokens.size(0) < 1 || tokens.size(1) < 1) {
    throw InvalidArgument("tokens must be int64 [B, n, Q] with B, n >= 1, got " +
                          shape_string(tokens));
  }
  auto latent = quantizer->dequantize(tokens);            // [B, n, D]
  auto recon = decoder->forward(latent.transpose(1, 2));  // [B, 262, 4n]
  return recon.transpose(1, 2).contiguous();              // [B, 4n, 262]
}

}  // namespace hitmm
