// Iterative masked decoding of the interleaved base layer with the TMT (MaskGIT / MoMask style).
//
// Every editable position starts as [MASK]. Iteration i of I (t_i = i / (I - 1), or 0 when I = 1):
//   n_i = max(1, round(cos(pi / 2 * t_i) * m_b))  of the m_b editable positions of sample b are
//   masked: those with the lowest confidence so far (never-predicted ones first); one TMT forward
//   over the doubled batch gives CFG logits uncond + guidance * (cond - uncond); codes are drawn
//   (token_sampling.h) for the masked positions, and their confidence is kept for the next
//   remasking (as log-probabilities plus choice_noise * (1 - t_{i+1}) * Gumbel noise when
//   choice_noise > 0, so early decisions are spread over the timeline instead of going to the
//   codes the model is surest of everywhere, MaskGIT's choice temperature). Positions that were not masked at iteration i stay fixed from then on, so after the
//   last iteration every editable position holds a code. Fixed (non-editable) positions keep the
//   known code throughout and condition every prediction: that is temporal editing.
#pragma once
#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <functional>

#include "hitmm/model/tmt.h"
#include "hitmm/sample/sampling_options.h"

namespace hitmm {

// Called after each iteration with (iterations done, iterations); returning false cancels
// (the sampler throws Cancelled).
using IterationCallback = std::function<bool(int64_t, int64_t)>;

// Positions masked at iteration i of I: max(1, round(cos(pi / 2 * t_i) * m)) capped at m,
// t_i = i / (I - 1) (0 when I = 1). editable [B] int64 -> [B] int64.
at::Tensor remask_counts(const at::Tensor& editable, int64_t iteration, int64_t iterations);

// cond [B, Dt]; lengths [B] int64 per-person token lengths n_b; known [B, 2n] int64 codes (read
// where not editable); editable [B, 2n] bool (only real positions count) -> [B, 2n] int64 codes
// at real positions, [PAD] after them. swap [B] bool or undefined: the active role sits on the
// odd positions (person 2) instead (identity_pe.h). Inference mode and tmt->eval() are the caller's.
at::Tensor sample_base_layer(Tmt& tmt, const at::Tensor& cond, const at::Tensor& lengths,
                             const at::Tensor& known, const at::Tensor& editable,
                             const SamplingOptions& options, const at::Generator& generator,
                             const IterationCallback& on_iteration = {}, const at::Tensor& swap = {});

}  // namespace hitmm
