// Condition dropout and classifier-free guidance (CFG), shared by the TMT and the TRT.
//
// Training: drop = sample_cond_drop(B, p, gen); the model replaces cond[b] by its learned null
// embedding where drop[b] is true (apply_cond_drop).
// Inference, one forward over a doubled batch:
//   x2 = cfg_double(x)            [B, ...] -> [2B, ...]   (every per-sample input)
//   drop2 = cfg_drop_mask(B)      [2B] bool: first half conditioned, second half null
//   logits2 = model(x2, ..., drop2)
//   logits = cfg_combine(logits2, s) = uncond + s * (cond - uncond)   [B, ...]
// s = 1 gives the conditioned logits; s = 0 the unconditioned ones.
#pragma once
#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <cstdint>

namespace hitmm {

// [B] bool, each true with probability prob.
at::Tensor sample_cond_drop(int64_t batch, double prob, const at::Generator& generator);
// cond [B, Dt], drop [B] bool or undefined, null_cond [Dt] -> [B, Dt].
at::Tensor apply_cond_drop(const at::Tensor& cond, const at::Tensor& drop, const at::Tensor& null_cond);

at::Tensor cfg_double(const at::Tensor& x);  // [B, ...] -> [2B, ...]; undefined stays undefined
at::Tensor cfg_drop_mask(int64_t batch);     // [2B] bool
// logits [2B, ...] (conditioned half first) -> [B, ...]
at::Tensor cfg_combine(const at::Tensor& logits, double scale);

}  // namespace hitmm
