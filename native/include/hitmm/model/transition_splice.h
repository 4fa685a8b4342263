// Transition splices for TMT training: samples whose text changes at a seam, as the second segment
// of a sequence or an edit with a new text sees it.
//
//   tokens [B, 2n] interleaved base layer, lengths [B], swap [B]
//     --splice_transitions--> tokens [B, 2n], region [B, 2n] bool
//
// A sample drawn (probability `prob`) keeps its length n_i but becomes c tokens per person of
// another sample (the next row with the same person order; c a uniform 15-50% of n_i, at most
// that row's length) followed by its own first n_i - c tokens (a suffix region, as a sequence
// continues), or, half the time, its own last n_i - c tokens followed by the other sample's first
// c tokens (a prefix region). The region is its own stretch, both persons: its caption describes
// the region only, the other sample's tokens are context of another kind. Rows not drawn come
// back as they are with an all-false region. Draws nothing when prob is 0.
#pragma once
#include <ATen/core/Generator.h>
#include <ATen/core/Tensor.h>

namespace hitmm {

struct SplicedTokens {
  at::Tensor tokens;  // [B, 2n] int64
  at::Tensor region;  // [B, 2n] bool: the positions the sample's own caption describes
};

// tokens [B, 2n] int64 (pads anything), lengths [B] int64 in [1, n], swap [B] bool or undefined.
SplicedTokens splice_transitions(const at::Tensor& tokens, const at::Tensor& lengths, const at::Tensor& swap,
                                 const at::Generator& generator, double prob);

// Partner swaps, as a one-person edit with a new text sees it (the kept other person does another
// kind): a sample drawn (probability `prob`) keeps one person's tokens (either, evenly) and takes
// the other person's from another sample (the next row with the same person order and at least its
// length: that row's first n_i tokens of the same place on the timeline); the region is a stretch of
// the kept person (a uniform 30-100% of n_i, at a uniform start), which its own caption describes.
// Rows not drawn, or without such a row, come back as they are with an all-false region.
SplicedTokens swap_partners(const at::Tensor& tokens, const at::Tensor& lengths, const at::Tensor& swap,
                            const at::Generator& generator, double prob);

}  // namespace hitmm
