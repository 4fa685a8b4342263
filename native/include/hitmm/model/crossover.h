// Crossover merge / split: the two persons' token sequences on one timeline.
//
//   a [B, n(, Q)], b [B, n(, Q)], lengths n_b [B]
//     -> merged [B, 2n(, Q)] = [a_0 b_0 a_1 b_1 ... a_{n_b-1} b_{n_b-1} PAD ... PAD]
//
// Both persons of a sample share its length n_b (1 <= n_b <= n), so the 2 * n_b real tokens come
// first and every pad sits at the END of the sample's interleaved sequence. Index convention
// (0-based, used throughout the model layer): merged position 2t holds the first person's token
// t, position 2t + 1 the second person's. With swap[b] = true the second person is placed first
// ([b_0 a_0 b_1 a_1 ...]); crossover_split undoes the same swap, so split(merge(a, b)) == (a, b)
// on real positions and pad_value everywhere else. Any dtype and any trailing dims work.
#pragma once
#include <ATen/core/Tensor.h>

#include <cstdint>
#include <string>
#include <utility>

namespace hitmm {

// a, b [B, n, ...] of one shape; lengths [B] int64 in [1, n]; swap [B] bool or undefined (= none).
// Returns [B, 2n, ...] with pad_value at positions >= 2 * n_b.
at::Tensor crossover_merge(const at::Tensor& a, const at::Tensor& b, const at::Tensor& lengths,
                           double pad_value = -1, const at::Tensor& swap = at::Tensor());

// merged [B, 2n, ...] -> (a, b) [B, n, ...] each, pad_value at positions >= n_b.
std::pair<at::Tensor, at::Tensor> crossover_split(const at::Tensor& merged, const at::Tensor& lengths,
                                                  double pad_value = -1,
                                                  const at::Tensor& swap = at::Tensor());

// Real (non-pad) positions of an interleaved sequence: [B, n_tokens] bool, true where
// position < 2 * n_b. n_tokens must be even and >= 2 * max(n_b).
at::Tensor interleaved_real_mask(const at::Tensor& lengths, int64_t n_tokens);

// Checks lengths [batch] int64 with every entry in [1, max_length]; InvalidArgument naming `name`.
void expect_lengths(const at::Tensor& lengths, int64_t batch, int64_t max_length,
                    const std::string& name = "lengths");
// Checks swap: undefined, or [batch] bool.
void expect_swap(const at::Tensor& swap, int64_t batch, const std::string& name = "swap");

}  // namespace hitmm
