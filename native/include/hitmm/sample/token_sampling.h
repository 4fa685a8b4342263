// Drawing codes from logits, the one random step of every sampler.
//   logits [B, L, K] -> codes [B, L] int64, confidence [B, L] = softmax(logits)[code]
// temperature 0 picks the argmax; otherwise codes are drawn from softmax(logits / temperature)
// restricted to the top_k most likely codes (top_k 0 = all K), with the given generator only.
#pragma once
#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <cstdint>

namespace hitmm {

struct SampledCodes {
  at::Tensor codes;       // [B, L] int64
  at::Tensor confidence;  // [B, L] float32 in [0, 1]
};

// InvalidArgument for temperature < 0 or top_k < 0.
SampledCodes sample_codes(const at::Tensor& logits, double temperature, int64_t top_k,
                          const at::Generator& generator);

}  // namespace hitmm
