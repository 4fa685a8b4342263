#include "hitmm/tokenizer/residual_vq.h"

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

ResidualVqImpl::ResidualVqImpl(const QuantizerConfig& config) : config_(config) {
  config_.validate();
  layers = register_module("layers", torch::nn::ModuleList());
  for (int64_t q = 0; q < config_.n_layers; ++q) {
    quantizers_.push_back(Quantizer(config_));
    layers->push_back(quantizers_.back());
  }
}

int64_t ResidualVqImpl::sample_active_layers(const at::Generator& generator) const {
  if (config_.quantize_dropout_prob <= 0.0) return config_.n_layers;
  auto draw = at::empty({1}, torch::TensorOptions().dtype(torch::kDouble));
  draw.uniform_(0.0, 1.0, generator);
  if (draw.item<double>() >= config_.quantize_dropout_prob) return config_.n_layers;
  auto k =
      at::randint(config_.n_layers, {1}, generator, torch::TensorOptions().dtype(torch::kLong));
  return k.item<int64_t>() + 1;
}

ResidualVqOutput ResidualVqImpl::forward(const torch::Tensor& x, const at::Generator& generator,
                                         int64_t n_active_layers) {
  expect_shape(x, {-1, config_.code_dim}, "residual quantizer input");
  if (n_active_layers < 0 || n_active_layers > config_.n_layers) {
    throw InvalidArgument("n_active_layers must be in [0, " + std::to_string(config_.n_layers) +
                          "], got " + std::to_string(n_active_layers));
  }
  ResidualVqOutput out;
  out.n_active_layers = n_active_layers > 0 ? n_active_layers
                        : is_training()     ? sample_active_layers(generator)
                                            : config_.n_layers;
  out.indices = torch::full({x.size(0), config_.n_layers}, -1,
                            torch::TensorOptions().dtype(torch::kLong));  // [N, Q]
  auto residual = x;
  auto sum = torch::zeros_like(x.detach());  // [N, D]
  std::vector<torch::Tensor> commitments;
  for (int64_t q = 0; q < out.n_active_layers; ++q) {
    auto step = quantizers_[static_cast<size_t>(q)]->forward(residual, generator);
    out.indices.select(1, q).copy_(step.indices);
    commitments.push_back(step.commitment);
    sum = sum + step.codes;
    residual = residual - step.codes;
  }
  out.quantized = x + (sum - x).detach();
  out.commitment = torch::stack(commitments).mean();
  return out;
}

torch::Tensor ResidualVqImpl::quantize(const torch::Tensor& x) const {
  torch::NoGradGuard no_grad;
  expect_shape(x, {-1, config_.code_dim}, "residual quantizer input");
  auto residual = x.detach().clone();
  auto indices = torch::empty({x.size(0), config_.n_layers},
                              torch::TensorOptions().dtype(torch::kLong));  // [N, Q]
  for (int64_t q = 0; q < config_.n_layers; ++q) {
    const auto& layer = quantizers_[static_cast<size_t>(q)];
    auto idx = layer->nearest(residual);  // [N]
    indices.select(1, q).copy_(idx);
    residual.sub_(layer->codebook.index_select(0, idx));
  }
  return indices;
}

torch::Tensor ResidualVqImpl::dequantize(const torch::Tensor& indices) const {
  torch::NoGradGuard no_grad;
  if (!indices.defined() || indices.dim() < 1 || indices.size(-1) < 1 ||
      indices.size(-1) > config_.n_layers || indices.scalar_type() != torch::kLong) {
    throw InvalidArgument("tokens must be int64 [..., Q] with 1 <= Q <= " +
                          std::to_string(config_.n_layers) + ", got " + shape_string(indices));
  }
  if (indices.numel() > 0) {
    const int64_t lo = indices.min().item<int64_t>();
    const int64_t hi = indices.max().item<int64_t>();
    if (lo < -1 || hi >= config_.n_codes) {
      throw InvalidArgument("token values must be in [-1, " + std::to_string(config_.n_codes - 1) +
                            "], got values in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                            "]");
    }
  }
  auto shape = indices.sizes().vec();
  shape.back() = config_.code_dim;
  auto out = torch::zeros(shape, torch::TensorOptions().dtype(torch::kFloat));  // [..., D]
  for (int64_t q = 0; q < indices.size(-1); ++q) {
    out.add_(quantizers_[static_cast<size_t>(q)]->lookup(indices.select(-1, q)));
  }
  return out;
}

torch::Tensor code_usage(const torch::Tensor& indices, int64_t n_codes) {
  if (!indices.defined() || indices.dim() < 1 || indices.scalar_type() != torch::kLong) {
    throw InvalidArgument("code_usage needs int64 tokens [..., Q], got " + shape_string(indices));
  }
  if (n_codes < 1) throw InvalidArgument("n_codes must be >= 1");
  const int64_t n_layers = indices.size(-1);
  auto rows = indices.reshape({-1, n_layers});  // [M, Q]
  auto usage = torch::zeros({n_layers, n_codes}, torch::TensorOptions().dtype(torch::kLong));
  for (int64_t q = 0; q < n_layers; ++q) {
    auto column = rows.select(1, q);
    auto valid = column.masked_select(column.ge(0).logical_and(column.lt(n_codes)));
    usage[q].copy_(torch::bincount(valid, {}, n_codes));
  }
  return usage;
}

torch::Tensor code_perplexity(const torch::Tensor& indices, int64_t n_codes) {
  auto usage = code_usage(indices, n_codes).to(torch::kDouble);  // [Q, K]
  auto total = usage.sum(1, /*keepdim=*/true);                   // [Q, 1]
  auto p = usage / total.clamp_min(1.0);
  auto entropy = -(p * torch::log(p.clamp_min(1e-300))).sum(1);  // [Q]
  return torch::where(total.squeeze(1) > 0, torch::exp(entropy), torch::zeros_like(entropy));
}

}  // namespace hitmm
