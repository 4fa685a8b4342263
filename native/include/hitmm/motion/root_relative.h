// The root-relative form of the 262-d features: what the tokenizer sees.
//
// In the 262-d features every joint position is absolute in person 1's canonical frame, so a
// person who walks three metres, or stands a metre from the other, has position channels that
// span metres. The root-relative form subtracts each frame's pelvis X and Z from every joint's X
// and Z (heights stay above the floor) and zeroes the pelvis X/Z channels; where the body is comes
// back from the pelvis velocity channels (unchanged) and the start point:
//   pelvis_xz[t] = start_xz + sum_{s < t} velocity_pelvis_xz[s]
// which is exact for features made by encode_features (velocity[s] = p[s + 1] - p[s]).
//
// The anchored form is the root-relative one with the pelvis's own X/Z channels left absolute (in
// the pair's shared frame, person 1's canonical one): every other joint's X/Z is still relative to
// its pelvis, but where each body stands is read from the tokens themselves, not integrated from
// velocities and placed from a start point, so the two bodies' relation over time is carried by
// both persons' tokens (HiTMM keeps person 2 in person 1's canonical frame for this reason).
#pragma once
#include <ATen/core/Tensor.h>

#include <string>

namespace hitmm {

// Which form a batch or a normaliser holds.
enum class FeatureSpace { absolute, root_relative, anchored };
// "absolute" | "root_relative" | "anchored" (InvalidArgument naming the allowed ones otherwise).
FeatureSpace parse_feature_space(const std::string& name);
std::string feature_space_name(FeatureSpace space);

// features [..., T, 262] absolute -> [..., T, 262] root-relative.
at::Tensor to_root_relative(const at::Tensor& features);
// The pelvis X/Z of frame 0: features [..., T, 262] absolute -> [..., 2] metres.
at::Tensor root_start(const at::Tensor& features);
// The pelvis X/Z displacement since frame 0 (the pelvis velocities of the frames before t):
// features [..., T, 262] (any form) -> [..., T, 2] metres.
at::Tensor pelvis_displacement(const at::Tensor& features);
// local [..., T, 262] root-relative, start [..., 2] -> [..., T, 262] absolute.
at::Tensor from_root_relative(const at::Tensor& local, const at::Tensor& start);
// features [..., T, 262] absolute -> [..., T, 262] anchored, and back (exact).
at::Tensor to_anchored(const at::Tensor& features);
at::Tensor from_anchored(const at::Tensor& anchored);
// features in `space` -> that space from absolute (identity for FeatureSpace::absolute).
at::Tensor to_space(const at::Tensor& features, FeatureSpace space);
// features [..., T, 262] in `space` -> absolute; start [..., 2] is used by root_relative only.
at::Tensor from_space(const at::Tensor& features, FeatureSpace space, const at::Tensor& start);
// features in `space` -> root-relative (the pose without where the body is): the anchored form
// with its pelvis X/Z zeroed; root-relative features as they are. Not for absolute ones.
at::Tensor pose_of(const at::Tensor& features, FeatureSpace space);
// The pelvis X/Z path that anchored features [..., T, 262] hold -> [..., T, 2].
at::Tensor anchor_path(const at::Tensor& anchored);

}  // namespace hitmm
