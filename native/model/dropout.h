// Dropout that draws from an explicit generator (the model's dropout generator), so that
// training forwards are reproducible from a seed. Identity outside training or for p = 0.
#pragma once
#include <ATen/ATen.h>
#include <ATen/core/Generator.h>

namespace hitmm {

inline at::Tensor seeded_dropout(const at::Tensor& x, double p, bool training, const at::Generator& generator) {
  if (!training || p <= 0.0) return x;
  auto keep = at::empty_like(x).bernoulli_(1.0 - p, generator);  // 1 with probability 1 - p
  return x * keep / (1.0 - p);
}

}  // namespace hitmm
