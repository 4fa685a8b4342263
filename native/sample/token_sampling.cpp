#include "hitmm/sample/token_sampling.h"

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

SampledCodes sample_codes(const at::Tensor& logits, double temperature, int64_t top_k,
                          const at::Generator& generator) {
  if (!(temperature >= 0.0)) throw InvalidArgument("temperature must be >= 0");
  if (top_k < 0) throw InvalidArgument("top_k must be >= 0 (0 = all codes)");
  if (!logits.defined() || logits.dim() != 3) {
    throw InvalidArgument("logits must be [B, L, K], got " + shape_string(logits));
  }
  auto x = logits.to(at::kFloat);
  const int64_t K = x.size(-1);
  auto probs = at::softmax(x, -1);  // [B, L, K]
  SampledCodes out;
  if (temperature == 0.0) {
    out.codes = x.argmax(-1);
  } else {
    auto scaled = x / temperature;
    if (top_k > 0 && top_k < K) {
      auto kth = std::get<0>(scaled.topk(top_k, -1)).narrow(-1, top_k - 1, 1);  // [B, L, 1]
      scaled = scaled.masked_fill(scaled < kth, -std::numeric_limits<float>::infinity());
    }
    auto p = at::softmax(scaled, -1).reshape({-1, K});                // [B*L, K]
    out.codes = at::multinomial(p, 1, false, generator).reshape(x.sizes().slice(0, 2));  // [B, L]
  }
  out.confidence = probs.gather(-1, out.codes.unsqueeze(-1)).squeeze(-1);  // [B, L]
  return out;
}

}  // namespace hitmm
