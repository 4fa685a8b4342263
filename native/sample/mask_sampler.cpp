#include "hitmm/sample/mask_sampler.h"

#include <ATen/ATen.h>

#include <cmath>

#include "hitmm/model/crossover.h"
#include "hitmm/model/masking.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"
#include "hitmm/sample/token_sampling.h"

namespace hitmm {

namespace {

void check_range(double value, double lo, double hi, const char* field) {
  if (!(value >= lo && value <= hi)) {
    throw InvalidArgument(std::string(field) + " = " + std::to_string(value) +
                          " is outside the allowed range [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
  }
}

}  // namespace

void SamplingOptions::validate() const {
  check_range(static_cast<double>(iterations), 1, 100, "iterations");
  check_range(cfg_tmt, 0, 50, "cfg_tmt");
  check_range(cfg_trt, 0, 50, "cfg_trt");
  check_range(temperature, 0, 10, "temperature");
  check_range(static_cast<double>(top_k), 0, 1e9, "top_k");
  check_range(choice_noise, 0, 50, "choice_noise");
}

at::Tensor remask_counts(const at::Tensor& editable, int64_t i, int64_t I) {
  const double t = I > 1 ? static_cast<double>(i) / static_cast<double>(I - 1) : 0.0;
  auto n = at::round(editable.to(at::kDouble) * std::cos(M_PI / 2.0 * t)).clamp_min(1).to(at::kLong);
  return at::minimum(n, editable);
}

at::Tensor sample_base_layer(Tmt& tmt, const at::Tensor& cond, const at::Tensor& lengths,
                             const at::Tensor& known, const at::Tensor& editable_in,
                             const SamplingOptions& options, const at::Generator& generator,
                             const IterationCallback& on_iteration, const at::Tensor& swap) {
  options.validate();
  const int64_t n_codes = tmt->config().n_codes;
  expect_shape(known, {-1, -1}, "known");
  const int64_t B = known.size(0), L = known.size(1);
  expect_shape(editable_in, {B, L}, "editable");
  expect_lengths(lengths, B, L / 2, "lengths");
  auto real = interleaved_real_mask(lengths, L);                       // [B, L]
  auto editable = editable_in.to(at::kBool) & real;                    // [B, L]
  auto m = editable.sum(1);                                            // [B] editable counts
  const auto pad = at::full({B, L}, pad_token(n_codes), at::kLong);
  auto tokens = at::where(real, known.to(at::kLong).clamp(0, n_codes - 1), pad);  // [B, L]
  // Remasking score so far (log-probability, plus noise): -inf = not yet predicted, +inf = fixed
  // (known or decided for good).
  const auto fixed_score = at::full({B, L}, INFINITY, at::kDouble);
  auto score = at::where(editable, at::full({B, L}, -INFINITY, at::kDouble), fixed_score);
  const int64_t I = options.iterations;
  for (int64_t i = 0; i < I; ++i) {
    auto n_mask = remask_counts(m, i, I);                              // [B]
    auto rank = score.argsort(/*stable=*/true, 1).argsort(/*stable=*/true, 1);  // [B, L] 0 = least sure
    auto masked = rank < n_mask.unsqueeze(1);                          // [B, L]
    auto input = at::where(masked, at::full_like(tokens, mask_token(n_codes)), tokens);
    auto logits = tmt->guided_logits(input, lengths, cond, options.cfg_tmt, swap);  // [B, L, K]
    auto drawn = sample_codes(logits, options.temperature, options.top_k, generator);
    tokens = at::where(masked, drawn.codes, tokens);
    auto decided = editable & ~masked;
    auto fresh = drawn.confidence.to(at::kDouble).clamp_min(1e-30).log();  // [B, L]
    const double noise = options.choice_noise * (1.0 - static_cast<double>(i + 1) / static_cast<double>(I));
    if (noise > 0) {
      auto u = at::rand({B, L}, generator, at::kDouble).clamp(1e-12, 1.0 - 1e-12);
      fresh = fresh - noise * (-u.log()).log();  // + noise * Gumbel(0, 1)
    }
    score = at::where(masked, fresh, at::where(decided, fixed_score, score));
    if (on_iteration && !on_iteration(i + 1, I)) throw Cancelled("generation cancelled");
  }
  return tokens;
}

}  // namespace hitmm
