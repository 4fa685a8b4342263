#include "hitmm/model/length_estimator.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include "hitmm/core/json_fields.h"
#include "dropout.h"
#include "model_checks.h"

namespace hitmm {


void LengthEstimatorConfig::validate() const {
  const std::string what = "length estimator config";
  if (name.empty()) throw InvalidArgument(what + ": name must not be empty");
  check_int(what, cond_dim, 1, 65536, "cond_dim");
  check_int(what, hidden, 1, 65536, "hidden");
  check_real(what, dropout, 0.0, 1.0, "dropout", false, true);
  check_int(what, min_tokens, 1, 65536, "min_tokens");
  check_int(what, max_tokens, min_tokens, 65536, "max_tokens");
}

std::string LengthEstimatorConfig::to_json() const {
  Json j{{"name", name},       {"cond_dim", cond_dim},     {"hidden", hidden},
                       {"dropout", dropout}, {"min_tokens", min_tokens}, {"max_tokens", max_tokens}};
  return j.dump(2);
}

LengthEstimatorConfig LengthEstimatorConfig::from_json(const std::string& text, const std::string& source_name) {
  return read_config<LengthEstimatorConfig>(text, source_name, "length estimator config", [](FieldReader& r, LengthEstimatorConfig& c) {
    r.text("name", c.name);
    r.integer("cond_dim", c.cond_dim);
    r.integer("hidden", c.hidden);
    r.real("dropout", c.dropout);
    r.integer("min_tokens", c.min_tokens);
    r.integer("max_tokens", c.max_tokens);
  });
}

LengthEstimatorImpl::LengthEstimatorImpl(const LengthEstimatorConfig& config)
    : config_(config), dropout_generator_(at::make_generator<at::CPUGeneratorImpl>(0)) {
  config_.validate();
  fc1 = register_module("fc1", torch::nn::Linear(config_.cond_dim, config_.hidden));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({config_.hidden})));
  fc2 = register_module("fc2", torch::nn::Linear(config_.hidden, config_.hidden));
  out = register_module("out", torch::nn::Linear(config_.hidden, config_.n_bins()));
}

void LengthEstimatorImpl::set_dropout_seed(uint64_t seed) { dropout_generator_.set_current_seed(seed); }

torch::Tensor LengthEstimatorImpl::forward(const torch::Tensor& cond) {
  expect_shape(cond, {-1, config_.cond_dim}, "cond");
  expect_cond(cond, cond.size(0), config_.cond_dim);
  auto h = torch::gelu(norm->forward(fc1->forward(cond)));                    // [B, hidden]
  h = torch::gelu(fc2->forward(seeded_dropout(h, config_.dropout, is_training(), dropout_generator_)));
  return out->forward(h);                                                    // [B, n_bins]
}

torch::Tensor LengthEstimatorImpl::length_to_bin(const torch::Tensor& lengths) const {
  if (!lengths.defined() || lengths.scalar_type() != torch::kLong || lengths.dim() != 1) {
    throw InvalidArgument("lengths must be an int64 tensor of shape [B], got " + shape_string(lengths));
  }
  return lengths.clamp(config_.min_tokens, config_.max_tokens) - config_.min_tokens;
}

torch::Tensor LengthEstimatorImpl::bin_to_length(const torch::Tensor& bins) const {
  return bins + config_.min_tokens;
}

torch::Tensor LengthEstimatorImpl::loss(const torch::Tensor& cond, const torch::Tensor& lengths) {
  auto bins = length_to_bin(lengths);
  auto logits = forward(cond);
  expect_shape(lengths, {logits.size(0)}, "lengths");
  return torch::cross_entropy_loss(logits, bins);
}

torch::Tensor LengthEstimatorImpl::argmax_lengths(const torch::Tensor& cond) {
  torch::NoGradGuard no_grad;
  return bin_to_length(forward(cond).argmax(1));  // [B]
}

torch::Tensor LengthEstimatorImpl::sample_lengths(const torch::Tensor& cond, const at::Generator& generator,
                                                  double temperature) {
  if (!(temperature > 0.0)) throw InvalidArgument("temperature must be > 0, got " + std::to_string(temperature));
  torch::NoGradGuard no_grad;
  auto probs = torch::softmax(forward(cond) / temperature, 1);  // [B, n_bins]
  return bin_to_length(at::multinomial(probs, 1, false, generator).squeeze(1));
}

}  // namespace hitmm
