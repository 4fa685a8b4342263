#include "hitmm/model/placement_estimator.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include "hitmm/core/json_fields.h"
#include "dropout.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/root_relative.h"
#include "hitmm/motion/skeleton.h"
#include "model_checks.h"

namespace hitmm {

namespace {

constexpr int64_t joint_dims = 3 * n_joints;  // 66

int64_t input_width(const PlacementConfig& c) {
  return c.reads_path() ? c.cond_dim + 2 * joint_dims + 1 : c.cond_dim + 2 * n_feature_dims;
}

}  // namespace

void PlacementConfig::validate() const {
  const std::string what = "placement estimator config";
  if (name.empty()) throw InvalidArgument(what + ": name must not be empty");
  check_int(what, cond_dim, 1, 65536, "cond_dim");
  check_int(what, hidden, 1, 65536, "hidden");
  check_real(what, dropout, 0.0, 1.0, "dropout", false, true);
  if (inputs != "first_frame" && inputs != "path") {
    throw InvalidArgument(what + ": inputs = \"" + inputs + "\": allowed are first_frame, path");
  }
}

std::string PlacementConfig::to_json() const {
  Json j{{"name", name}, {"cond_dim", cond_dim}, {"hidden", hidden}, {"dropout", dropout}, {"inputs", inputs}};
  return j.dump(2);
}

PlacementConfig PlacementConfig::from_json(const std::string& text, const std::string& source_name) {
  return read_config<PlacementConfig>(text, source_name, "placement estimator config", [](FieldReader& r, PlacementConfig& c) {
    r.text("name", c.name);
    r.integer("cond_dim", c.cond_dim);
    r.integer("hidden", c.hidden);
    r.real("dropout", c.dropout);
    r.text("inputs", c.inputs);
  });
}

PlacementInput placement_input(const Normalizer& normalizer, const at::Tensor& local, const at::Tensor& frames) {
  if (local.dim() != 4 || local.size(1) != 2 || local.size(3) != n_feature_dims || local.size(2) < 1) {
    throw InvalidArgument("placement input: local features must be [B, 2, F >= 1, 262], got " +
                          shape_string(local));
  }
  const int64_t B = local.size(0), F = local.size(2), K = placement_path_samples;
  expect_shape(frames, {B}, "frames");
  expect_range(frames, 1, F, "frames");
  auto motion = normalizer.denormalize(local).to(torch::kFloat);  // [B, 2, F, 262] metres
  auto joints = motion.narrow(-1, feature_block::positions, joint_dims);                  // [B, 2, F, 66]
  auto displacement = pelvis_displacement(motion);                                         // [B, 2, F, 2] d(t)
  auto fraction = torch::linspace(0.0, 1.0, K, torch::kDouble);                            // [K]
  auto last = (frames.to(torch::kDouble) - 1).unsqueeze(1);                                // [B, 1]
  auto times = torch::round(fraction.unsqueeze(0) * last).to(torch::kLong);                // [B, K]
  auto index = times.view({B, 1, K, 1}).expand({B, 2, K, placement_path_dims});
  PlacementInput in;
  in.path = torch::cat({joints, displacement}, -1).gather(2, index).contiguous();          // [B, 2, K, 68]
  in.first = local.select(2, 0).contiguous();                                              // [B, 2, 262]
  return in;
}

PlacementEstimatorImpl::PlacementEstimatorImpl(const PlacementConfig& config)
    : config_(config), dropout_generator_(at::make_generator<at::CPUGeneratorImpl>(0)) {
  config_.validate();
  fc1 = register_module("fc1", torch::nn::Linear(input_width(config_), config_.hidden));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({config_.hidden})));
  fc2 = register_module("fc2", torch::nn::Linear(config_.hidden, config_.hidden));
  out = register_module("out", torch::nn::Linear(config_.hidden, config_.reads_path() ? 3 : 2));
}

void PlacementEstimatorImpl::set_dropout_seed(uint64_t seed) { dropout_generator_.set_current_seed(seed); }

torch::Tensor PlacementEstimatorImpl::mlp(const torch::Tensor& x) {
  auto h = torch::gelu(norm->forward(fc1->forward(x)));  // [..., hidden]
  h = torch::gelu(fc2->forward(seeded_dropout(h, config_.dropout, is_training(), dropout_generator_)));
  return out->forward(h);
}

torch::Tensor PlacementEstimatorImpl::from_first_frame(const torch::Tensor& cond, const torch::Tensor& first) {
  expect_shape(first, {cond.size(0), 2, n_feature_dims}, "first");
  return mlp(torch::cat({cond, first.reshape({cond.size(0), -1}).to(cond.dtype())}, 1));  // [B, Dt + 524] -> [B, 2]
}

torch::Tensor PlacementEstimatorImpl::from_path(const torch::Tensor& cond, const torch::Tensor& path) {
  const int64_t B = cond.size(0), K = placement_path_samples;
  expect_shape(path, {B, 2, K, placement_path_dims}, "path");
  expect_finite(path, "path");
  auto p = path.to(cond.dtype());
  auto joints1 = p.select(1, 0).narrow(-1, 0, joint_dims), joints2 = p.select(1, 1).narrow(-1, 0, joint_dims);
  auto d1 = p.select(1, 0).narrow(-1, joint_dims, 2), d2 = p.select(1, 1).narrow(-1, joint_dims, 2);  // [B, K, 2]
  auto time = torch::linspace(0.0, 1.0, K, cond.options()).view({1, K, 1}).expand({B, K, 1});
  auto x = torch::cat({cond.unsqueeze(1).expand({B, K, cond.size(1)}), joints1, joints2, time}, -1);  // [B, K, Dt + 133]
  auto o = mlp(x);                                                   // [B, K, 3]
  auto weight = torch::softmax(o.select(-1, 0), 1).unsqueeze(-1);    // [B, K, 1]
  auto offsets = o.narrow(-1, 1, 2) + d1 - d2;                       // [B, K, 2]
  return (weight * offsets).sum(1);                                  // [B, 2]
}

torch::Tensor PlacementEstimatorImpl::forward(const torch::Tensor& cond, const PlacementInput& input) {
  expect_cond(cond, cond.size(0), config_.cond_dim);
  return config_.reads_path() ? from_path(cond, input.path) : from_first_frame(cond, input.first);
}

torch::Tensor PlacementEstimatorImpl::loss(const torch::Tensor& cond, const PlacementInput& input,
                                           const torch::Tensor& offset) {
  auto predicted = forward(cond, input);
  expect_shape(offset, {predicted.size(0), 2}, "offset");
  return (predicted - offset.to(predicted.dtype())).abs().mean();
}

}  // namespace hitmm
