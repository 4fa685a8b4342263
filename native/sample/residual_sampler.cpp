#include "hitmm/sample/residual_sampler.h"

#include <ATen/ATen.h>

#include "hitmm/model/crossover.h"
#include "hitmm/core/tensor_checks.h"
#include "hitmm/sample/token_sampling.h"

namespace hitmm {

at::Tensor sample_residual_layers(Trt& trt, const at::Tensor& cond, const at::Tensor& lengths,
                                  const at::Tensor& base, const at::Tensor& known,
                                  const at::Tensor& editable_in, const SamplingOptions& options,
                                  const at::Generator& generator, const at::Tensor& swap) {
  options.validate();
  const int64_t Q = trt->config().n_quantizers;
  expect_shape(base, {-1, -1}, "base");
  const int64_t B = base.size(0), L = base.size(1);
  expect_shape(editable_in, {B, L}, "editable");
  if (known.defined()) expect_shape(known, {B, L, Q}, "known");
  auto real = interleaved_real_mask(lengths, L);  // [B, L]
  auto editable = editable_in.to(at::kBool) & real;
  auto tokens = at::full({B, L, Q}, -1, at::kLong);                        // [B, L, Q]
  tokens.select(2, 0).copy_(at::where(real, base.to(at::kLong), at::full_like(base, -1, at::kLong)));
  const int64_t top = trt->config().top_layer();
  for (int64_t q = 1; q < Q; ++q) {
    at::Tensor drawn = at::full({B, L}, -1, at::kLong);  // layers above `top` stay absent
    if (q <= top) {
      auto layer = at::full({B}, q, at::kLong);
      auto logits = trt->guided_logits(tokens, layer, lengths, cond, options.cfg_trt, swap);  // [B, L, K]
      drawn = sample_codes(logits, options.temperature, options.top_k, generator).codes;
    }
    auto chosen = known.defined() ? at::where(editable, drawn, known.select(2, q)) : drawn;
    tokens.select(2, q).copy_(at::where(real, chosen, at::full_like(chosen, -1)));
  }
  return tokens;
}

}  // namespace hitmm
