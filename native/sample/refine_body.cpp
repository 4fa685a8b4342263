#include "refine_body.h"

#include <ATen/ATen.h>

#include "hitmm/motion/skeleton.h"

namespace hitmm::refine {

namespace {

// below[j]: bit k set when joint k lies under j (k != j).
std::array<uint32_t, kJoints> joints_below() {
  std::array<uint32_t, kJoints> below{};
  for (int k = 1; k < kJoints; ++k) {
    for (int p = joint_parents[k]; p >= 0; p = joint_parents[p]) below[p] |= 1u << k;
  }
  return below;
}

const std::array<uint32_t, kJoints> kBelow = joints_below();

}  // namespace

Body::Body(const at::Tensor& joints, const at::Tensor& rotations, const at::Tensor& offsets)
    : T_(joints.size(0)),
      pos_(static_cast<size_t>(T_ * kJoints)),
      global_(static_cast<size_t>(T_ * kJoints)),
      turned_(static_cast<size_t>(T_), 0),
      changed_(static_cast<size_t>(T_), 0) {
  const at::Tensor j = joints.to(at::kDouble).contiguous();    // [T, 22, 3]
  const at::Tensor r = rotations.to(at::kDouble).contiguous(); // [T, 22, 4]
  const at::Tensor o = offsets.to(at::kDouble).contiguous();   // [22, 3]
  const double* jp = j.data_ptr<double>();
  const double* rp = r.data_ptr<double>();
  const double* op = o.data_ptr<double>();
  for (int k = 0; k < kJoints; ++k) offsets_[k] = {op[3 * k], op[3 * k + 1], op[3 * k + 2]};
  for (int64_t t = 0; t < T_; ++t) {
    for (int k = 0; k < kJoints; ++k) {
      const int64_t i = t * kJoints + k;
      pos_[i] = {jp[3 * i], jp[3 * i + 1], jp[3 * i + 2]};
      const Quat local{rp[4 * i], rp[4 * i + 1], rp[4 * i + 2], rp[4 * i + 3]};
      global_[i] = k == 0 ? local : global_[t * kJoints + joint_parents[k]] * local;
    }
  }
}

double Body::bone_length(int64_t t, int j) const { return norm(pos(t, j) - pos(t, joint_parents[j])); }

void Body::shift(int64_t t, V3 d) {
  for (int k = 0; k < kJoints; ++k) pos(t, k) = pos(t, k) + d;
  changed_[t] = 1;
}

void Body::swing(int64_t t, int j, int c, V3 dir) {
  turn(t, j, between(pos(t, c) - pos(t, j), dir), between(rotate(global(t, j), offsets_[c]), dir));
}

void Body::turn(int64_t t, int j, Quat positions, Quat globals) {
  const V3 origin = pos(t, j);
  const uint32_t moved = kBelow[j] | (1u << j);
  for (int k = 0; k < kJoints; ++k) {
    if (!(moved >> k & 1u)) continue;
    const int64_t i = t * kJoints + k;
    if (k != j) pos_[i] = origin + rotate(positions, pos_[i] - origin);
    global_[i] = normalized(globals * global_[i]);
  }
  turned_[t] |= moved;
  changed_[t] = 1;
}

void Body::reach(int64_t t, int root, int mid, int end, V3 target, V3 pole) {
  const V3 r = pos(t, root), m = pos(t, mid), e = pos(t, end);
  const double l1 = norm(m - r), l2 = norm(e - m);
  if (l1 < 1e-9 || l2 < 1e-9) return;
  const double d = std::clamp(norm(target - r), std::abs(l1 - l2) * (1 + 1e-6) + 1e-9, (l1 + l2) * (1 - 1e-6));
  // The hinge: the normal of the limb's plane as its rotations give it (forward kinematics of the
  // rest bones: the joint positions of a generated motion need not lie in that plane), else of the
  // positions' plane, else of the plane through the pole when the limb is straight.
  V3 hinge = cross(rotate(global(t, root), offsets_[mid]), rotate(global(t, mid), offsets_[end]));
  if (norm(hinge) < 1e-4 * norm(offsets_[mid]) * norm(offsets_[end])) hinge = cross(m - r, e - m);
  if (norm(hinge) < 1e-4 * l1 * l2) hinge = cross(m - r, pole);
  hinge = unit_or(hinge, unit_or(cross(m - r, V3{1, 0, 0}), V3{0, 0, 1}));
  // Bend: the interior angle at mid that puts end at distance d from root; of the two turns by
  // the angle's change about the hinge, the one that does.
  const double now = std::acos(std::clamp(dot(r - m, e - m) / (l1 * l2), -1.0, 1.0));
  const double want = std::acos(std::clamp((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2), -1.0, 1.0));
  const Quat open = axis_angle(hinge, want - now), close = axis_angle(hinge, now - want);
  const auto gap = [&](Quat q) { return std::abs(norm(m + rotate(q, e - m) - r) - d); };
  const Quat bend = gap(open) <= gap(close) ? open : close;
  turn(t, mid, bend, bend);
  // Aim: the root turns the bent limb onto the target.
  const Quat aim = between(pos(t, end) - r, target - r);
  turn(t, root, aim, aim);
}

void Body::aim(int64_t t, int j, int c, V3 target) {
  const V3 dir = target - pos(t, j);
  if (norm(dir) < 1e-9) return;
  swing(t, j, c, dir);
}

void Body::write(at::Tensor& joints, at::Tensor& rotations) const {
  auto ja = joints.accessor<float, 3>();     // [T, 22, 3]
  auto ra = rotations.accessor<float, 3>();  // [T, 22, 4]
  for (int64_t t = 0; t < T_; ++t) {
    if (!changed_[t]) continue;
    for (int k = 0; k < kJoints; ++k) {
      const V3 p = pos(t, k);
      ja[t][k][0] = static_cast<float>(p.x);
      ja[t][k][1] = static_cast<float>(p.y);
      ja[t][k][2] = static_cast<float>(p.z);
      if (!(turned_[t] >> k & 1u)) continue;
      const Quat parent = k == 0 ? Quat{} : global(t, joint_parents[k]);
      const Quat local = normalized(conjugate(parent) * global(t, k));
      ra[t][k][0] = static_cast<float>(local.w);
      ra[t][k][1] = static_cast<float>(local.x);
      ra[t][k][2] = static_cast<float>(local.y);
      ra[t][k][3] = static_cast<float>(local.z);
    }
  }
}

}  // namespace hitmm::refine
