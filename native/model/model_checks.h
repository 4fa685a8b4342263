// Argument checks shared by the model layer's forwards (InvalidArgument naming the argument).
#pragma once
#include <ATen/ATen.h>

#include <string>

#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

inline void expect_cond(const at::Tensor& cond, int64_t batch, int64_t cond_dim) {
  expect_shape(cond, {batch, cond_dim}, "cond");
  if (!cond.is_floating_point()) throw InvalidArgument("cond must be a floating-point tensor");
  expect_finite(cond, "cond");
}

// An interleaved token sequence: int64 [B, 2n].
inline void expect_tokens(const at::Tensor& tokens, const std::string& name) {
  if (!tokens.defined() || tokens.scalar_type() != at::kLong || tokens.dim() != 2 || tokens.size(1) % 2 != 0) {
    throw InvalidArgument(name + " must be an int64 tensor of shape [B, 2n], got " + shape_string(tokens));
  }
}

inline void expect_range(const at::Tensor& values, int64_t lo, int64_t hi, const std::string& name) {
  if (values.numel() == 0) return;
  const int64_t min = values.min().item<int64_t>(), max = values.max().item<int64_t>();
  if (min < lo || max > hi) {
    throw InvalidArgument(name + " must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got values in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
}

}  // namespace hitmm
