#include "hitmm/model/masking.h"

#include <ATen/ATen.h>

#include <cmath>
#include <utility>

#include "hitmm/model/crossover.h"
#include "hitmm/core/errors.h"
#include "hitmm/core/tensor_checks.h"
#include "model_checks.h"

namespace hitmm {

namespace {

constexpr double pi = 3.14159265358979323846;

// Per row, true at the `counts` positions with the lowest score: scores [B, L], counts [B].
at::Tensor lowest(const at::Tensor& scores, const at::Tensor& counts) {
  auto ranks = scores.argsort(/*dim=*/1, /*descending=*/false).argsort(/*dim=*/1, /*descending=*/false);  // [B, L] rank
  return ranks.lt(counts.unsqueeze(1));
}

// Region masks, as temporal editing sees them: for each sample drawn with probability
// options.region_prob, a contiguous stretch of its timeline (a uniform fraction in [0.1, 0.7] of
// its n_b tokens, at a uniform start) of both persons (half the time) or of one of them; with
// probability options.reaction_prob instead, the whole timeline of one person (either, evenly),
// as a reaction regenerates it against the other kept whole. The rest of the sample is context.
// real [B, 2n] bool, lengths [B] -> region [B, 2n] bool and whether each sample uses one [B]
// bool. Draws nothing when both probabilities are 0.
std::pair<at::Tensor, at::Tensor> region_masks(const at::Tensor& real, const at::Tensor& lengths,
                                               const at::Generator& generator, const MaskingOptions& options) {
  const int64_t batch = real.size(0), length = real.size(1);
  auto f64 = at::TensorOptions().dtype(at::kDouble);
  const double region_prob = options.region_prob, any_prob = options.region_prob + options.reaction_prob;
  if (any_prob <= 0.0) return {at::zeros({batch, length}, at::kBool), at::zeros({batch}, at::kBool)};
  auto draws = at::rand({batch, 4}, generator, f64);  // [B, 4]: use, size, start, persons
  auto use = draws.select(1, 0).lt(any_prob);
  auto reaction = draws.select(1, 0).ge(region_prob).logical_and(use);  // [B]
  auto n = lengths.to(at::kDouble);
  auto size = at::maximum((0.1 + 0.6 * draws.select(1, 1)) * n, at::ones_like(n)).round();  // [B] tokens
  auto start = (draws.select(1, 2) * (n - size + 1)).floor().clamp_min(0);                 // [B]
  size = at::where(reaction, n, size);
  start = at::where(reaction, at::zeros_like(start), start);
  // < 0.5 both, < 0.75 person 1 only, else person 2 only; a reaction: < 0.5 person 1, else person 2
  auto who = at::where(reaction, 0.5 + 0.5 * draws.select(1, 3), draws.select(1, 3));
  auto position = at::arange(length, f64);                                                    // [2n]
  auto t = (position / 2).floor().unsqueeze(0);                                                // [1, 2n] time step
  auto person = at::fmod(position, 2.0).unsqueeze(0);                                          // [1, 2n] 0 or 1
  auto in_time = t.ge(start.unsqueeze(1)).logical_and(t.lt((start + size).unsqueeze(1)));
  auto both = who.lt(0.5).unsqueeze(1), first = who.lt(0.75).unsqueeze(1);
  auto in_person = both.logical_or(first.logical_and(person.eq(0))).logical_or(first.logical_not().logical_and(person.eq(1)));
  auto region = in_time.logical_and(in_person).logical_and(real).logical_and(use.unsqueeze(1));
  return {region, use};
}

at::Tensor code(Replacement r) { return at::scalar_tensor(static_cast<int64_t>(r), at::kLong); }

}  // namespace

at::Tensor cosine_schedule(const at::Tensor& tau) { return at::cos(tau * (pi / 2.0)); }
double cosine_schedule(double tau) { return std::cos(tau * pi / 2.0); }

at::Tensor mask_counts(const at::Tensor& tau, const at::Tensor& lengths) {
  auto real = (2 * lengths).to(at::kDouble);                          // [B]
  auto n = (cosine_schedule(tau.to(at::kDouble)) * real).round();     // [B]
  return at::minimum(n.clamp_min(1.0), real).to(at::kLong);
}

void MaskingOptions::validate() const {
  if (!(region_prob >= 0.0 && region_prob <= 1.0)) {
    throw InvalidArgument("masking options: region_prob = " + std::to_string(region_prob) + " is outside [0, 1]");
  }
  if (!(reaction_prob >= 0.0 && region_prob + reaction_prob <= 1.0)) {
    throw InvalidArgument("masking options: reaction_prob = " + std::to_string(reaction_prob) +
                          " must be >= 0 with region_prob + reaction_prob <= 1");
  }
  bool ok = mask_prob >= 0.0 && random_prob >= 0.0 && mask_prob + random_prob <= 1.0;
  if (!ok) {
    throw InvalidArgument("masking options: mask_prob = " + std::to_string(mask_prob) + " and random_prob = " +
                          std::to_string(random_prob) + " must be >= 0 with a sum <= 1");
  }
}

MaskedInput mask_for_training(const at::Tensor& tokens, const at::Tensor& lengths, int64_t n_codes,
                              const at::Generator& generator, const MaskingOptions& options,
                              const at::Tensor& tau, const at::Tensor& given_region) {
  options.validate();
  if (n_codes < 2) throw InvalidArgument("n_codes must be >= 2, got " + std::to_string(n_codes));
  expect_tokens(tokens, "tokens");
  const int64_t batch = tokens.size(0), length = tokens.size(1);
  expect_lengths(lengths, batch, length / 2);
  auto real = interleaved_real_mask(lengths, length);  // [B, 2n]
  auto real_tokens = tokens.masked_select(real);
  if (real_tokens.numel() > 0 && (real_tokens.min().item<int64_t>() < 0 || real_tokens.max().item<int64_t>() >= n_codes)) {
    throw InvalidArgument("tokens must hold codes in [0, " + std::to_string(n_codes) +
                          ") at real positions, got values in [" + std::to_string(real_tokens.min().item<int64_t>()) +
                          ", " + std::to_string(real_tokens.max().item<int64_t>()) + "]");
  }
  at::Tensor times;
  if (tau.defined()) {
    expect_shape(tau, {batch}, "tau");
    if (!tau.is_floating_point() || tau.min().item<double>() < 0.0 || tau.max().item<double>() > 1.0) {
      throw InvalidArgument("tau must be floating point with values in [0, 1]");
    }
    times = tau.to(at::kDouble);
  } else {
    times = at::rand({batch}, generator, at::TensorOptions().dtype(at::kDouble));  // [B] ~ U(0, 1)
  }
  auto counts = mask_counts(times, lengths);  // [B]
  auto [region, in_region] = region_masks(real, lengths, generator, options);  // [B, 2n], [B]
  if (given_region.defined()) {
    expect_shape(given_region, {batch, length}, "given_region");
    auto given = given_region.to(at::kBool).logical_and(real);
    auto has = given.any(1);  // [B]
    region = at::where(has.unsqueeze(1), given, region);
    in_region = in_region.logical_or(has);
  }
  // A region sample selects its share gamma(tau) of the region's positions, never the context.
  auto region_real = region.sum(1).to(at::kDouble);
  auto region_counts = at::minimum((cosine_schedule(times) * region_real).round().clamp_min(1.0), region_real).to(at::kLong);
  counts = at::where(in_region, region_counts, counts);

  auto f64 = at::TensorOptions().dtype(at::kDouble);
  auto outside = at::where(in_region.unsqueeze(1), region.logical_not(), real.logical_not());
  auto scores = at::rand({batch, length}, generator, f64).masked_fill(outside, 2.0);  // pads and context last
  auto selected = lowest(scores, counts);                                                          // [B, 2n]
  auto u = at::rand({batch, length}, generator, f64);
  auto to_mask = selected.logical_and(u.lt(options.mask_prob));
  auto to_random = selected.logical_and(u.ge(options.mask_prob)).logical_and(u.lt(options.mask_prob + options.random_prob));
  auto random_codes = at::randint(n_codes, {batch, length}, generator, at::TensorOptions().dtype(at::kLong));

  MaskedInput out;
  out.input = at::where(to_mask, at::scalar_tensor(mask_token(n_codes), at::kLong), tokens);
  out.input = at::where(to_random, random_codes, out.input).masked_fill(real.logical_not(), pad_token(n_codes));
  out.selected = selected;
  out.replacement = at::where(selected, code(Replacement::kept), code(Replacement::none));
  out.replacement = at::where(to_random, code(Replacement::random), out.replacement);
  out.replacement = at::where(to_mask, code(Replacement::mask), out.replacement);
  out.tau = times;
  out.n_masked = counts;
  return out;
}

MaskedInput step_unroll(const MaskedInput& first, const at::Tensor& logits, const at::Tensor& lengths,
                        int64_t n_codes, double tau_step) {
  expect_tokens(first.input, "first.input");
  const int64_t batch = first.input.size(0), length = first.input.size(1);
  expect_shape(logits, {batch, length, n_codes}, "logits");
  expect_lengths(lengths, batch, length / 2);
  if (!(tau_step >= 0.0 && tau_step <= 1.0)) {
    throw InvalidArgument("tau_step must lie in [0, 1], got " + std::to_string(tau_step));
  }
  at::NoGradGuard no_grad;
  auto best = at::softmax(logits.detach().to(at::kFloat), -1).max(-1);  // confidence, prediction [B, 2n]
  auto confidence = std::get<0>(best).to(at::kDouble);
  auto predicted = std::get<1>(best);
  auto filled = at::where(first.selected, predicted, first.input);     // [B, 2n]

  auto tau_next = (first.tau + tau_step).clamp_max(1.0);
  auto counts = at::minimum(mask_counts(tau_next, lengths), first.n_masked);  // [B]
  auto remask = lowest(confidence.masked_fill(first.selected.logical_not(), 2.0), counts);  // [B, 2n]

  MaskedInput out;
  out.input = filled.masked_fill(remask, mask_token(n_codes));
  out.selected = first.selected;
  out.replacement = at::where(first.selected, code(Replacement::predicted), code(Replacement::none));
  out.replacement = at::where(remask, code(Replacement::mask), out.replacement);
  out.tau = tau_next;
  out.n_masked = counts;
  return out;
}

at::Tensor masked_cross_entropy(const at::Tensor& logits, const at::Tensor& targets, const at::Tensor& loss_mask) {
  if (!logits.defined() || logits.dim() != 3) {
    throw InvalidArgument("logits must have shape [B, L, K], got " + shape_string(logits));
  }
  const int64_t batch = logits.size(0), length = logits.size(1), n_classes = logits.size(2);
  expect_shape(targets, {batch, length}, "targets");
  expect_shape(loss_mask, {batch, length}, "loss_mask");
  if (targets.scalar_type() != at::kLong) throw InvalidArgument("targets must be int64");
  if (loss_mask.scalar_type() != at::kBool) throw InvalidArgument("loss_mask must be bool");
  if (targets.numel() > 0 && targets.max().item<int64_t>() >= n_classes) {
    throw InvalidArgument("targets must be < " + std::to_string(n_classes) + " (the number of classes), got " +
                          std::to_string(targets.max().item<int64_t>()));
  }
  auto valid = loss_mask.logical_and(targets.ge(0)).reshape({-1});  // [B * L]
  auto ce = at::cross_entropy_loss(logits.reshape({-1, n_classes}), targets.clamp_min(0).reshape({-1}), {},
                                   at::Reduction::None);            // [B * L]
  return (ce * valid.to(ce.dtype())).sum() / valid.sum().clamp_min(1).to(ce.dtype());
}

}  // namespace hitmm
