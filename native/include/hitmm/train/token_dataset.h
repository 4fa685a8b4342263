// Token dumps for the transformers' training: every clip encoded once by the trained tokenizer,
// as it is and, as the mirror policy says (augment.h), mirrored (left/right, with the captions'
// words swapped).
//
//   clip joints [2, T, 22, 3] -> features [2, T-1, 262] (person 1's frame) -> tokens [2, n, Q]
//   + what the placement estimator reads of the motion decoded from the tokens (its first frames
//   [2, 262] and path samples [2, K, 68], placement_estimator.h) and the offset of person 2's start
//   from person 1's [2] metres.
// Batches are seeded by (seed, index) like data/batches.h: a mirrored or plain variant, a random
// caption of the clip, and a random person swap (which person sits first on the timeline).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

#include "hitmm/data/augment.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/motion/normalizer.h"
#include "hitmm/tokenizer/rvq_vae.h"

namespace hitmm {

struct TokenClip {
  at::Tensor tokens;  // [2, n, Q] int64
  at::Tensor first;   // [2, 262] normalised root-relative frame 0, decoded from the tokens
  at::Tensor path;    // [2, K, 68] placement_input's path of the decoded motion
  at::Tensor offset;  // [2] metres
  std::vector<std::string> captions;
};

struct MotionTokenBatch {
  at::Tensor tokens;   // [B, 2n, Q] interleaved (crossover_merge with swap), -1 at pads
  at::Tensor lengths;  // [B] per-person token lengths
  at::Tensor swap;     // [B] bool
  at::Tensor first;    // [B, 2, 262] (persons in clip order, not swapped)
  at::Tensor path;     // [B, 2, K, 68] (the same order)
  at::Tensor offset;   // [B, 2]
  std::vector<std::string> captions;
};

class TokenDataset {
 public:
  // Clips longer than max_frames are cut to their first max_frames frames.
  static TokenDataset encode(const InterHumanDataset& data, RvqVae& tokenizer,
                             const Normalizer& normalizer, int64_t max_frames,
                             MirrorPolicy mirror = MirrorPolicy::sided);
  size_t size() const { return clips_.size(); }  // the clips, plus the mirrored ones
  const TokenClip& clip(size_t i) const { return clips_.at(i); }
  std::vector<std::string> all_captions() const;

  // crop > 0: a clip longer than crop tokens per person is cut to a random window of crop tokens
  // (both persons at the same times); first / path / offset then still describe the whole clip.
  MotionTokenBatch batch(int64_t batch_size, uint64_t seed, int64_t index, int64_t crop = 0,
                         double swap_probability = 0.5) const;

 private:
  std::vector<TokenClip> clips_;
};

}  // namespace hitmm
