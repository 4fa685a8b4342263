#include "hitmm/model/placement_estimator.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include "hitmm/core/json_fields.h"
#include "dropout.h"
#include "hitmm/motion/features.h"
#include "model_checks.h"

namespace hitmm {


void PlacementConfig::validate() const {
  const std::string what = "placement estimator config";
  if (name.empty()) throw InvalidArgument(what + ": name must not be empty");
  check_int(what, cond_dim, 1, 65536, "cond_dim");
  check_int(what, hidden, 1, 65536, "hidden");
  check_real(what, dropout, 0.0, 1.0, "dropout", false, true);
}

std::string PlacementConfig::to_json() const {
  Json j{{"name", name}, {"cond_dim", cond_dim}, {"hidden", hidden}, {"dropout", dropout}};
  return j.dump(2);
}

PlacementConfig PlacementConfig::from_json(const std::string& text, const std::string& source_name) {
  return read_config<PlacementConfig>(text, source_name, "placement estimator config", [](FieldReader& r, PlacementConfig& c) {
    r.text("name", c.name);
    r.integer("cond_dim", c.cond_dim);
    r.integer("hidden", c.hidden);
    r.real("dropout", c.dropout);
  });
}

PlacementEstimatorImpl::PlacementEstimatorImpl(const PlacementConfig& config)
    : config_(config), dropout_generator_(at::make_generator<at::CPUGeneratorImpl>(0)) {
  config_.validate();
  const int64_t in = config_.cond_dim + 2 * n_feature_dims;
  fc1 = register_module("fc1", torch::nn::Linear(in, config_.hidden));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({config_.hidden})));
  fc2 = register_module("fc2", torch::nn::Linear(config_.hidden, config_.hidden));
  out = register_module("out", torch::nn::Linear(config_.hidden, 2));
}

void PlacementEstimatorImpl::set_dropout_seed(uint64_t seed) { dropout_generator_.set_current_seed(seed); }

torch::Tensor PlacementEstimatorImpl::forward(const torch::Tensor& cond, const torch::Tensor& first) {
  expect_cond(cond, cond.size(0), config_.cond_dim);
  expect_shape(first, {cond.size(0), 2, n_feature_dims}, "first");
  auto x = torch::cat({cond, first.reshape({cond.size(0), -1})}, 1);        // [B, Dt + 524]
  auto h = torch::gelu(norm->forward(fc1->forward(x)));                      // [B, hidden]
  h = torch::gelu(fc2->forward(seeded_dropout(h, config_.dropout, is_training(), dropout_generator_)));
  return out->forward(h);                                                    // [B, 2]
}

torch::Tensor PlacementEstimatorImpl::loss(const torch::Tensor& cond, const torch::Tensor& first,
                                           const torch::Tensor& offset) {
  auto predicted = forward(cond, first);
  expect_shape(offset, {predicted.size(0), 2}, "offset");
  return (predicted - offset.to(predicted.dtype())).abs().mean();
}

}  // namespace hitmm
