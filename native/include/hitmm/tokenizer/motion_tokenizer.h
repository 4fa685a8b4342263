// Absolute 262-d features <-> tokens: the tokenizer's feature form (its config's space), the normaliser and the RVQ-VAE
// together, so callers (evaluation, the transformers' training, the Pipeline) never handle the
// tokenizer's internal form.
//
//   features [B, T, 262] absolute, metres -> tokens [B, n, Q] + starts [B, 2] (frame-0 pelvis X/Z)
//   tokens [B, n, Q'] + starts [B, 2]      -> features [B, 4n, 262] absolute (caller crops)
// Root-relative tokenizers: the starts carry where each person begins and everything after frame 0
// is in the tokens (the pelvis path is integrated from the decoded velocities, root_relative.h).
// Anchored tokenizers: the tokens say where each body is; the starts are not used to decode.
#pragma once
#include <torch/types.h>

#include "hitmm/motion/normalizer.h"
#include "hitmm/tokenizer/rvq_vae.h"

namespace hitmm {

struct TokenizedMotion {
  torch::Tensor tokens;  // [B, n, Q] int64, -1 past each sequence's token length
  torch::Tensor starts;  // [B, 2] float32 metres
};

// The model must be in eval mode; the normaliser is the one saved with it (in its form).
// Read-only: concurrent calls on one model are safe.
TokenizedMotion tokenize_motion(RvqVae& model, const Normalizer& normalizer,
                                const torch::Tensor& features, const torch::Tensor& lengths = {});
torch::Tensor detokenize_motion(RvqVae& model, const Normalizer& normalizer,
                                const torch::Tensor& tokens, const torch::Tensor& starts);

}  // namespace hitmm
