#include "hitmm/model/cfg.h"

#include <ATen/ATen.h>

#include <cmath>

#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

at::Tensor sample_cond_drop(int64_t batch, double prob, const at::Generator& generator) {
  if (!(prob >= 0.0 && prob <= 1.0)) {
    throw InvalidArgument("cond drop probability must lie in [0, 1], got " + std::to_string(prob));
  }
  return at::rand({batch}, generator, at::TensorOptions().dtype(at::kDouble)).lt(prob);
}

at::Tensor apply_cond_drop(const at::Tensor& cond, const at::Tensor& drop, const at::Tensor& null_cond) {
  if (!drop.defined()) return cond;
  if (drop.scalar_type() != at::kBool) throw InvalidArgument("drop_cond must be a bool tensor, got " + shape_string(drop));
  expect_shape(drop, {cond.size(0)}, "drop_cond");
  return at::where(drop.unsqueeze(1), null_cond.unsqueeze(0).to(cond.dtype()), cond);  // [B, Dt]
}

at::Tensor cfg_double(const at::Tensor& x) {
  if (!x.defined()) return x;
  return at::cat({x, x}, 0);
}

at::Tensor cfg_drop_mask(int64_t batch) {
  auto opts = at::TensorOptions().dtype(at::kBool);
  return at::cat({at::zeros({batch}, opts), at::ones({batch}, opts)}, 0);
}

at::Tensor cfg_combine(const at::Tensor& logits, double scale) {
  if (!logits.defined() || logits.dim() < 1 || logits.size(0) % 2 != 0) {
    throw InvalidArgument("logits must have an even first dimension 2B, got " + shape_string(logits));
  }
  if (!std::isfinite(scale)) throw InvalidArgument("CFG scale must be finite");
  auto halves = logits.chunk(2, 0);  // cond [B, ...], uncond [B, ...]
  return halves[1] + scale * (halves[0] - halves[1]);
}

}  // namespace hitmm
