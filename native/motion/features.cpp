#include "hitmm/motion/features.h"

#include <cmath>

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

constexpr int foot_joints[4] = {l_ankle, l_foot, r_ankle, r_foot};

void check_motion(const at::Tensor& t, int64_t last, const char* name) {
  expect_shape(t, {-1, n_joints, last}, name);
}

// Rotates points [..., 3] about +Y by angle.
at::Tensor rotate_y(const at::Tensor& p, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  auto x = p.select(-1, 0), y = p.select(-1, 1), z = p.select(-1, 2);
  return at::stack({x * c + z * s, y, z * c - x * s}, -1);
}

at::Tensor yaw_quat(double angle, const at::TensorOptions& opts) {
  return quat_from_yaw(at::full({}, angle, opts.dtype(at::kDouble))).to(opts.dtype());
}

at::Tensor mirror_index(at::Device device) {
  return at::tensor(std::vector<int64_t>(joint_mirror.begin(), joint_mirror.end()),
                    at::TensorOptions().dtype(at::kLong).device(device));
}

// positions-like block [..., 66]: negate x, swap left/right joints.
at::Tensor mirror_points(const at::Tensor& block) {
  auto shape = block.sizes().vec();
  auto p = block.reshape({-1, n_joints, 3}).index_select(1, mirror_index(block.device()));
  p = p * at::tensor({-1.0f, 1.0f, 1.0f}, p.options());
  return p.reshape(shape);
}

// rotation block [..., 126] of joints 1..21: R' = M R M with M = diag(-1, 1, 1), joints swapped.
at::Tensor mirror_rotations(const at::Tensor& block) {
  auto shape = block.sizes().vec();
  std::vector<int64_t> index;
  for (int j = 1; j < n_joints; ++j) index.push_back(joint_mirror[j] - 1);
  auto r = block.reshape({-1, n_joints - 1, 6})
               .index_select(1, at::tensor(index, at::TensorOptions().dtype(at::kLong)));
  // kRot6dLayout [R00 R10 R20 R01 R11 R21] under M R M: the entries with one x index flip.
  r = r * at::tensor({1.0f, -1.0f, -1.0f, -1.0f, 1.0f, 1.0f}, r.options());
  return r.reshape(shape);
}

}  // namespace

at::Tensor zup_to_yup(const at::Tensor& p) {
  return at::stack({p.select(-1, 0), p.select(-1, 2), -p.select(-1, 1)}, -1);
}

at::Tensor yup_to_zup(const at::Tensor& p) {
  return at::stack({p.select(-1, 0), -p.select(-1, 2), p.select(-1, 1)}, -1);
}

CanonicalFrame canonical_frame(const at::Tensor& positions) {
  check_motion(positions, 3, "positions");
  auto p = positions.to(at::kDouble);
  CanonicalFrame frame;
  frame.floor_y = p.select(-1, 1).min().item<double>();
  frame.origin_x = p[0][pelvis][0].item<double>();
  frame.origin_z = p[0][pelvis][2].item<double>();
  auto across = p[0][r_hip] - p[0][l_hip];
  // forward = up x across = (across_z, 0, -across_x)
  const double fx = across[2].item<double>(), fz = -across[0].item<double>();
  if (std::hypot(fx, fz) < 1e-9) {
    throw InvalidArgument("cannot find the facing of frame 0: the hips coincide on the ground plane");
  }
  frame.yaw = -std::atan2(fx, fz);
  return frame;
}

at::Tensor to_canonical(const at::Tensor& points, const CanonicalFrame& f) {
  auto shift = at::tensor({f.origin_x, f.floor_y, f.origin_z}, points.options().dtype(at::kDouble));
  return rotate_y(points.to(at::kDouble) - shift, f.yaw).to(points.scalar_type());
}

at::Tensor from_canonical(const at::Tensor& points, const CanonicalFrame& f) {
  auto shift = at::tensor({f.origin_x, f.floor_y, f.origin_z}, points.options().dtype(at::kDouble));
  return (rotate_y(points.to(at::kDouble), -f.yaw) + shift).to(points.scalar_type());
}

at::Tensor rotate_to_canonical(const at::Tensor& quats, const CanonicalFrame& f) {
  return quat_multiply(yaw_quat(f.yaw, quats.options()).expand_as(quats), quats);
}

at::Tensor rotate_from_canonical(const at::Tensor& quats, const CanonicalFrame& f) {
  return quat_multiply(yaw_quat(-f.yaw, quats.options()).expand_as(quats), quats);
}

at::Tensor foot_contacts(const at::Tensor& positions) {
  check_motion(positions, 3, "positions");
  if (positions.size(0) < 2) throw InvalidArgument("foot contacts need at least 2 frames");
  auto idx = at::tensor(std::vector<int64_t>(foot_joints, foot_joints + 4), at::kLong);
  auto feet = positions.index_select(1, idx).to(at::kFloat);  // [T, 4, 3]
  auto step = (feet.slice(0, 1) - feet.slice(0, 0, -1)).pow(2).sum(-1);  // [T-1, 4]
  auto height = feet.slice(0, 0, -1).select(-1, 1);                       // [T-1, 4]
  auto limit = at::tensor({contact_height_ankle, contact_height_foot, contact_height_ankle,
                           contact_height_foot}, at::kFloat);
  return ((step < contact_velocity_threshold) & (height < limit)).to(at::kFloat);
}

at::Tensor encode_features(const at::Tensor& positions, const at::Tensor& rotations) {
  check_motion(positions, 3, "positions");
  check_motion(rotations, 4, "rotations");
  const int64_t T = positions.size(0);
  if (T < 2) throw InvalidArgument("features need at least 2 frames, got " + std::to_string(T));
  if (rotations.size(0) != T) {
    throw InvalidArgument("positions and rotations differ in frame count: " + std::to_string(T) +
                          " vs " + std::to_string(rotations.size(0)));
  }
  auto p = positions.to(at::kFloat);
  auto pos = p.slice(0, 0, -1).reshape({T - 1, 66});
  auto vel = (p.slice(0, 1) - p.slice(0, 0, -1)).reshape({T - 1, 66});
  auto rot = quat_to_rot6d(rotations.to(at::kFloat).slice(0, 0, -1).slice(1, 1))
                 .reshape({T - 1, 126});
  return at::cat({pos, vel, rot, foot_contacts(p)}, -1);  // [T-1, 262]
}

DecodedMotion decode_features(const at::Tensor& features) {
  expect_shape(features, {-1, n_feature_dims}, "features");
  if (features.size(0) < 1) throw InvalidArgument("features must hold at least one frame");
  auto f = features.to(at::kFloat);
  const int64_t N = f.size(0);
  auto pos = f.slice(1, feature_block::positions, feature_block::velocities).reshape({N, n_joints, 3});
  auto vel = f.slice(1, feature_block::velocities, feature_block::rotations).reshape({N, n_joints, 3});
  auto last = (pos[N - 1] + vel[N - 1]).unsqueeze(0);
  DecodedMotion out;
  out.positions = at::cat({pos, last}, 0);  // [N+1, 22, 3]
  auto r6 = f.slice(1, feature_block::rotations, feature_block::contacts).reshape({N, n_joints - 1, 6});
  auto local = rot6d_to_quat(r6);                                        // [N, 21, 4]
  local = at::cat({local, local.slice(0, N - 1)}, 0);                    // [N+1, 21, 4]
  auto root = rotations_from_positions(out.positions, offsets_from_positions(out.positions))
                  .slice(1, 0, 1);                                       // [N+1, 1, 4]
  out.rotations = at::cat({root, local}, 1);                             // [N+1, 22, 4]
  auto contacts = (f.slice(1, feature_block::contacts) > 0.5).to(at::kFloat);
  out.contacts = at::cat({contacts, contacts.slice(0, N - 1)}, 0);       // [N+1, 4]
  return out;
}

PairFeatures encode_pair(const at::Tensor& joints, const at::Tensor& rotations) {
  expect_shape(joints, {2, -1, n_joints, 3}, "joints");
  expect_shape(rotations, {2, joints.size(1), n_joints, 4}, "rotations");
  PairFeatures out;
  out.frame = canonical_frame(joints[0]);
  // Local rotations of joints 1..21 do not depend on the world frame; the root's is not stored.
  out.person1 = encode_features(to_canonical(joints[0], out.frame), rotations[0]);
  out.person2 = encode_features(to_canonical(joints[1], out.frame), rotations[1]);
  return out;
}

at::Tensor mirror_features(const at::Tensor& features) {
  if (!features.defined() || features.dim() < 1 || features.size(-1) != n_feature_dims) {
    throw InvalidArgument("features must have shape [..., 262], got " + shape_string(features));
  }
  using namespace feature_block;
  auto contacts = features.slice(-1, feature_block::contacts);
  auto swapped = at::cat({contacts.slice(-1, 2, 4), contacts.slice(-1, 0, 2)}, -1);
  return at::cat({mirror_points(features.slice(-1, positions, velocities)),
                  mirror_points(features.slice(-1, velocities, rotations)),
                  mirror_rotations(features.slice(-1, rotations, feature_block::contacts)),
                  swapped},
                 -1);
}

}  // namespace hitmm
