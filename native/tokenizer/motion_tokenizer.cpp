#include "hitmm/tokenizer/motion_tokenizer.h"

#include "hitmm/motion/features.h"
#include "hitmm/motion/root_relative.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

TokenizedMotion tokenize_motion(RvqVae& model, const Normalizer& normalizer,
                                const torch::Tensor& features, const torch::Tensor& lengths) {
  torch::NoGradGuard no_grad;
  expect_shape(features, {-1, -1, n_feature_dims}, "features");
  expect_finite(features, "features");
  auto absolute = features.to(torch::kFloat);
  TokenizedMotion out;
  out.starts = root_start(absolute);                                               // [B, 2]
  const FeatureSpace space = model->config().feature_space();
  out.tokens = model->encode(normalizer.normalize(to_space(absolute, space)), lengths);  // [B, n, Q]
  return out;
}

torch::Tensor detokenize_motion(RvqVae& model, const Normalizer& normalizer,
                                const torch::Tensor& tokens, const torch::Tensor& starts) {
  torch::NoGradGuard no_grad;
  auto local = normalizer.denormalize(model->decode(tokens));  // [B, 4n, 262] in the tokenizer's form
  return from_space(local, model->config().feature_space(), starts.to(torch::kFloat));  // [B, 4n, 262]
}

}  // namespace hitmm
