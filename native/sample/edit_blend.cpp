#include "hitmm/sample/edit_blend.h"

#include <ATen/ATen.h>

#include <algorithm>

#include "hitmm/core/errors.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

void check_region(int64_t T, int64_t start, int64_t end, int64_t crossfade, const char* what) {
  if (start < 0 || end > T || start >= end || crossfade < 0) {
    throw InvalidArgument(std::string(what) + ": need 0 <= start < end <= T and crossfade >= 0");
  }
}

// Weight of the source at frame start + k of the region: a smoothstep from 1 to 0 over the
// crossfade inside each interior border (no velocity kink), 0 elsewhere.
double source_weight(int64_t k, int64_t len, bool left, bool right, int64_t crossfade) {
  auto fade = [crossfade](int64_t from_border) {
    const double x = static_cast<double>(from_border + 1) / static_cast<double>(crossfade + 1);
    return 1.0 - x * x * (3.0 - 2.0 * x);
  };
  double keep = 0.0;
  if (left && k < crossfade) keep = std::max(keep, fade(k));
  if (right && len - 1 - k < crossfade) keep = std::max(keep, fade(len - 1 - k));
  return keep;
}

// Frames [start, end) of source [T, ...] replaced by mix(k, keep) for k = 0 .. len - 1, keep being
// the source's weight there (source_weight); the source exactly elsewhere.
template <typename Mix>
at::Tensor crossfade_region(const at::Tensor& source, int64_t start, int64_t end, int64_t crossfade,
                            const char* what, const Mix& mix) {
  const int64_t T = source.size(0);
  check_region(T, start, end, crossfade, what);
  const bool left = start > 0, right = end < T;
  const int64_t len = end - start;
  auto out = source.clone();
  for (int64_t k = 0; k < len; ++k) out[start + k].copy_(mix(k, source_weight(k, len, left, right, crossfade)));
  return out;
}

}  // namespace

at::Tensor blend_region(const at::Tensor& source, const at::Tensor& regenerated, int64_t start,
                        int64_t end, int64_t crossfade) {
  expect_shape(source, {-1, n_joints, 3}, "source");
  expect_shape(regenerated, source.sizes().vec(), "regenerated");
  check_region(source.size(0), start, end, crossfade, "blend_region");
  const bool left = start > 0, right = end < source.size(0);
  auto xz = [](const at::Tensor& frame) {  // [22, 3] -> pelvis offset [3] with y = 0
    auto v = frame[pelvis].clone();
    v[1] = 0;
    return v;
  };
  auto d_left = xz(source[start]) - xz(regenerated[start]);
  auto d_right = xz(source[end - 1]) - xz(regenerated[end - 1]);
  if (!left && !right) d_left = d_right = at::zeros({3}, source.options());
  if (!left) d_left = d_right;
  if (!right) d_right = d_left;
  const int64_t len = end - start;
  return crossfade_region(source, start, end, crossfade, "blend_region", [&](int64_t k, double keep) {
    const double u = len > 1 ? static_cast<double>(k) / static_cast<double>(len - 1) : 0.0;
    auto moved = regenerated[start + k] + (d_left * (1.0 - u) + d_right * u);  // [22, 3]
    return source[start + k] * keep + moved * (1.0 - keep);
  });
}

at::Tensor blend_rotations(const at::Tensor& source, const at::Tensor& regenerated, int64_t start,
                           int64_t end, int64_t crossfade) {
  expect_shape(source, {-1, n_joints, 4}, "source rotations");
  expect_shape(regenerated, source.sizes().vec(), "regenerated rotations");
  return crossfade_region(source, start, end, crossfade, "blend_rotations", [&](int64_t k, double keep) {
    auto a = source[start + k], b = regenerated[start + k];               // [22, 4]
    b = b * at::where((a * b).sum(-1, true) < 0, -1.0, 1.0).to(b.dtype());  // the same hemisphere
    auto q = a * keep + b * (1.0 - keep);
    return q / q.norm(2, -1, true).clamp_min(1e-8);
  });
}

}  // namespace hitmm
