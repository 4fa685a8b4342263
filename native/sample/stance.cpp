#include "stance.h"

#include <ATen/ATen.h>

#include <algorithm>
#include <cmath>

#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm {

namespace {

double heading_of(const at::Tensor& v) { return std::atan2(-v[2].item<double>(), v[0].item<double>()); }

}  // namespace

double wrapped(double a) { return std::remainder(a, 2.0 * M_PI); }

Stance stance_at(const at::Tensor& joints, int64_t t) {
  const auto frame = joints.select(1, t).to(at::kDouble);  // [2, 22, 3]
  auto p = frame.select(1, pelvis).clone();                 // [2, 3]
  p.select(1, 1).zero_();
  const auto d = p[1] - p[0];
  Stance s;
  s.pelvises = p;
  s.middle = (p[0] + p[1]) * 0.5;
  s.distance = d.norm().item<double>();
  s.axis = d / std::max(s.distance, 1e-6);
  for (int k = 0; k < 2; ++k) {
    const auto left = frame[k][l_hip] - frame[k][r_hip];                            // [3]
    const auto forward = at::stack({-left[2], at::zeros_like(left[0]), left[0]});  // left x up
    const double toward = heading_of(k == 0 ? s.axis : -s.axis);
    s.facing[static_cast<size_t>(k)] = wrapped(heading_of(forward) - toward);
  }
  return s;
}

double heading(const Stance& s, int k) {
  return wrapped(heading_of(k == 0 ? s.axis : -s.axis) + s.facing[static_cast<size_t>(k)]);
}

double facing_change(const Stance& from, const Stance& to, int only) {
  double most = 0.0;
  for (int k = 0; k < 2; ++k) {
    if (only >= 0 && k != only) continue;
    const auto i = static_cast<size_t>(k);
    most = std::max(most, std::abs(wrapped(to.facing[i] - from.facing[i])));
  }
  return most;
}

Interaction placed_at(const Interaction& x, const Stance& to, int64_t anchor) {
  const Stance from = stance_at(x.joints, anchor);
  const auto yaw = at::full({}, heading_of(to.axis) - heading_of(from.axis), at::kDouble);
  const auto q = quat_from_yaw(yaw).to(x.joints.scalar_type());  // [4]
  Interaction out = x;
  const auto centred = x.joints - from.middle.to(x.joints.scalar_type());  // [2, T, 22, 3]
  out.joints = (quat_rotate(q.expand({x.joints.size(0), x.joints.size(1), x.joints.size(2), 4}), centred) +
                to.middle.to(x.joints.scalar_type()))
                   .contiguous();
  out.rotations = x.rotations.clone();
  auto root = out.rotations.select(2, pelvis);  // [2, T, 4]
  root.copy_(quat_multiply(q.expand(root.sizes()), root));
  return out;
}

Interaction placed_beside(const Interaction& x, const Stance& to, int kept, int64_t anchor) {
  const Stance own = stance_at(x.joints, anchor);
  Stance target = to;
  const double toward_other = kept == 0 ? 1.0 : -1.0;  // the axis runs from person 1 to person 2
  target.middle = to.pelvises[kept] + to.axis * (toward_other * 0.5 * own.distance);
  return placed_at(x, target, anchor);
}

int64_t closest_frame(const Interaction& x) {
  auto gap = x.joints.select(2, pelvis).to(at::kDouble);  // [2, T, 3]
  gap = (gap[1] - gap[0]).index_select(1, at::tensor({int64_t{0}, int64_t{2}}));  // [T, 2]
  return gap.norm(2, 1).argmin().item<int64_t>();
}

}  // namespace hitmm
