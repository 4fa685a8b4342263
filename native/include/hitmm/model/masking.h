// Masking of the interleaved base layer for TMT training, and the masked-token loss.
//
//   tokens [B, 2n] (codes at the 2 * n_b real positions) --mask_for_training--> input [B, 2n]
//   logits = tmt(input, ...)                                     [B, 2n, n_codes]
//   loss = masked_cross_entropy(logits, tokens, masked.selected)
//   optional step unroll: second = step_unroll(masked, logits, ...); tmt(second.input, ...)
//
// Schedule: gamma(tau) = cos(pi * tau / 2), tau ~ U(0, 1) per sample; the sample selects
// n_masked = max(1, round(gamma * 2 * n_b)) of its real positions uniformly at random (round
// half to even, as torch.round). Each selected token becomes [MASK] with probability
// mask_prob (0.8), a uniformly random code with probability random_prob (0.1), and is kept
// otherwise (0.1). Pads become [PAD] = n_codes + 1; [MASK] = n_codes. All randomness comes from
// the generator passed in.
// With region_prob > 0 a sample is, with that probability, masked as an edit is: only inside a
// contiguous stretch of its timeline (10-70% of it), of both persons or of one, selecting
// max(1, round(gamma * m)) of the m region positions; the rest stays as context. With
// reaction_prob > 0 a sample is, with that probability, masked as a reaction is: the region is one
// person's whole timeline, the other person is context.
#pragma once
#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <cstdint>

namespace hitmm {

inline int64_t mask_token(int64_t n_codes) { return n_codes; }
inline int64_t pad_token(int64_t n_codes) { return n_codes + 1; }

// gamma(tau) = cos(pi * tau / 2), elementwise.
at::Tensor cosine_schedule(const at::Tensor& tau);
double cosine_schedule(double tau);

// n_masked = max(1, round(gamma(tau) * 2 * n_b)): tau [B] float, lengths [B] int64 -> [B] int64.
at::Tensor mask_counts(const at::Tensor& tau, const at::Tensor& lengths);

struct MaskingOptions {
  double mask_prob = 0.8;    // selected -> [MASK]
  double random_prob = 0.1;  // selected -> random code; the rest are kept
  double region_prob = 0.0;  // a sample masks only inside a contiguous time region (editing's masks)
  double reaction_prob = 0.0;  // a sample masks one person's whole timeline (a reaction's masks)
  void validate() const;
};

// What a selected position was replaced by (MaskedInput::replacement).
enum class Replacement : int64_t { none = 0, mask = 1, random = 2, kept = 3, predicted = 4 };

struct MaskedInput {
  at::Tensor input;        // [B, 2n] int64: the model input, [PAD] at pads
  at::Tensor selected;     // [B, 2n] bool: positions the loss is computed on
  at::Tensor replacement;  // [B, 2n] int64 of Replacement
  at::Tensor tau;          // [B] float64: the schedule time each sample used
  at::Tensor n_masked;     // [B] int64: selected positions per sample
};

// tokens [B, 2n] int64 with codes in [0, n_codes) at real positions (pads are ignored),
// lengths [B] int64 per-person lengths n_b in [1, n]. tau [B] float in [0, 1] overrides the
// sampled schedule times (undefined = sample them). given_region [B, 2n] bool (optional, e.g.
// transition_splice.h): a row with a true position is masked only inside it, whatever was drawn.
MaskedInput mask_for_training(const at::Tensor& tokens, const at::Tensor& lengths, int64_t n_codes,
                              const at::Generator& generator, const MaskingOptions& options = {},
                              const at::Tensor& tau = at::Tensor(), const at::Tensor& given_region = at::Tensor());

// Step-unroll masking: take the first pass's predictions and build the second-pass input.
//   predicted = argmax(logits) at the selected positions (unselected positions keep their token)
//   tau_next = min(1, tau + tau_step); n_remask = clamp(round(gamma(tau_next) * 2 n_b), 1, n_masked)
//   the n_remask selected positions with the lowest confidence (softmax probability of the
//   prediction) become [MASK]; the rest keep the prediction.
// The result's `selected` is the first pass's selection (the loss targets stay the ground truth),
// replacement marks remasked positions as mask and filled-in ones as predicted, tau = tau_next,
// n_masked = n_remask. logits [B, 2n, n_codes] (gradients are not kept).
MaskedInput step_unroll(const MaskedInput& first, const at::Tensor& logits, const at::Tensor& lengths,
                        int64_t n_codes, double tau_step);

// Mean cross entropy over the positions where loss_mask is true and target >= 0:
// logits [B, L, K], targets [B, L] int64, loss_mask [B, L] bool -> scalar. With no such
// position the result is 0 (still differentiable).
at::Tensor masked_cross_entropy(const at::Tensor& logits, const at::Tensor& targets, const at::Tensor& loss_mask);

}  // namespace hitmm
