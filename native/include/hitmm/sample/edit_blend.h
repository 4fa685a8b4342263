// Joining a regenerated region to the motion around it (Pipeline::edit).
//   source, regenerated [T, 22, 3] one person's joints -> [T, 22, 3]
// Outside [start, end) the source is returned exactly. Inside, the regenerated motion is moved in
// X/Z so that its pelvis meets the source's at the region's first and last frames (the offset is
// interpolated linearly between the two; a border at the clip's start or end has no constraint),
// then crossfaded with the source (smoothstep weights) over `crossfade` frames inside each
// interior border.
#pragma once
#include <ATen/core/Tensor.h>

#include <cstdint>

namespace hitmm {

at::Tensor blend_region(const at::Tensor& source, const at::Tensor& regenerated, int64_t start,
                        int64_t end, int64_t crossfade);

// The same crossfade for rotations: source, regenerated [T, 22, 4] unit quaternions -> [T, 22, 4],
// normalised lerp on the same hemisphere inside the region, the source exactly outside it.
at::Tensor blend_rotations(const at::Tensor& source, const at::Tensor& regenerated, int64_t start,
                           int64_t end, int64_t crossfade);

}  // namespace hitmm
