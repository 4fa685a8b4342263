// The root-relative form of the 262-d features: what the tokenizer sees.
//
// In the 262-d features every joint position is absolute in person 1's canonical frame, so a
// person who walks three metres, or stands a metre from the other, has position channels that
// span metres. The root-relative form subtracts each frame's pelvis X and Z from every joint's X
// and Z (heights stay above the floor) and zeroes the pelvis X/Z channels; where the body is comes
// back from the pelvis velocity channels (unchanged) and the start point:
//   pelvis_xz[t] = start_xz + sum_{s < t} velocity_pelvis_xz[s]
// which is exact for features made by encode_features (velocity[s] = p[s + 1] - p[s]).
#pragma once
#include <ATen/core/Tensor.h>

namespace hitmm {

// Which form a batch or a normaliser holds.
enum class FeatureSpace { absolute, root_relative };

// features [..., T, 262] absolute -> [..., T, 262] root-relative.
at::Tensor to_root_relative(const at::Tensor& features);
// The pelvis X/Z of frame 0: features [..., T, 262] absolute -> [..., 2] metres.
at::Tensor root_start(const at::Tensor& features);
// local [..., T, 262] root-relative, start [..., 2] -> [..., T, 262] absolute.
at::Tensor from_root_relative(const at::Tensor& local, const at::Tensor& start);
// features in `space` -> that space from absolute (identity for FeatureSpace::absolute).
at::Tensor to_space(const at::Tensor& features, FeatureSpace space);

}  // namespace hitmm
