#include "hitmm/motion/kinematics.h"

#include <ATen/ATen.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "hitmm/core/errors.h"
#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Twist from a hinge's bend plane fades in between these bend angles (radians).
constexpr double kTwistFadeStart = 5.0 * kPi / 180.0;
constexpr double kTwistFadeEnd = 20.0 * kPi / 180.0;

std::string shape_str(const at::Tensor& t) { return c10::str(t.sizes()); }

void check_joints_last(const at::Tensor& t, int64_t n, const char* fn, const char* what) {
  if (t.dim() < 2 || t.size(-2) != n_joints || t.size(-1) != n) {
    throw InvalidArgument(std::string(fn) + ": expected " + what + " of shape [..., 22, " +
                          std::to_string(n) + "], got " + shape_str(t));
  }
}

at::Tensor joint(const at::Tensor& t, int j) { return t.select(-2, j); }

at::Tensor dot3(const at::Tensor& a, const at::Tensor& b) { return (a * b).sum(-1); }  // [...]

at::Tensor cross3(const at::Tensor& a, const at::Tensor& b) {
  at::Tensor ax = a.select(-1, 0), ay = a.select(-1, 1), az = a.select(-1, 2);
  at::Tensor bx = b.select(-1, 0), by = b.select(-1, 1), bz = b.select(-1, 2);
  return at::stack({ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx}, -1);
}

at::Tensor normalized(const at::Tensor& v) {
  return v / at::linalg_vector_norm(v, 2, {-1}, true).clamp_min(1e-12);
}

// Children of each joint, from joint_parents.
std::array<std::vector<int>, n_joints> joint_children() {
  std::array<std::vector<int>, n_joints> children;
  for (int j = 1; j < n_joints; ++j) children[joint_parents[j]].push_back(j);
  return children;
}

// Gram-Schmidt frame with columns (primary, secondary orthogonalised, their cross) [..., 3, 3].
at::Tensor two_vector_frame(const at::Tensor& primary, const at::Tensor& secondary) {
  at::Tensor e0 = normalized(primary);
  at::Tensor e1 = normalized(secondary - dot3(e0, secondary).unsqueeze(-1) * e0);
  return at::stack({e0, e1, cross3(e0, e1)}, -1);
}

// A joint whose global rotation comes from two vectors between its neighbours:
// primary = p[primary_to] - p[primary_from], secondary = p[secondary_to] - p[secondary_from].
// The primary axis runs up the spine, so that the spine chain is reproduced exactly; in a real
// capture whose hips or collars are not rigid with the spine, their error stays local to them.
struct FrameJoint {
  int self, primary_from, primary_to, secondary_from, secondary_to;
};
constexpr std::array<FrameJoint, 2> kFrameJoints = {{
    {pelvis, pelvis, spine1, l_hip, r_hip},
    {spine3, spine3, neck, l_collar, r_collar},
}};

// A joint whose twist follows the bend plane of its child (a hinge): bend_dir is where the
// grandchild moves, in the rest pose, when the hinge starts to flex.
struct HingeJoint {
  int self, child, grandchild;
  double bend_dir[3];
};
constexpr std::array<HingeJoint, 4> kHingeJoints = {{
    {l_hip, l_knee, l_ankle, {0.0, 0.0, -1.0}},  // the knee flexes the ankle backward
    {r_hip, r_knee, r_ankle, {0.0, 0.0, -1.0}},
    {l_shoulder, l_elbow, l_wrist, {0.0, 0.0, 1.0}},  // the elbow flexes the forearm forward
    {r_shoulder, r_elbow, r_wrist, {0.0, 0.0, 1.0}},
}};

// Rest-pose position of joint `to` minus that of joint `from`, from the offsets summed along each
// joint's chain to the root. offsets [..., 22, 3] -> [..., 3].
at::Tensor rest_vector(const at::Tensor& offsets, int from, int to) {
  at::Tensor v = at::zeros_like(joint(offsets, 0));
  for (int j = to; j > 0; j = joint_parents[j]) v = v + joint(offsets, j);
  for (int j = from; j > 0; j = joint_parents[j]) v = v - joint(offsets, j);
  return v;
}

// The current frame of a frame joint from joint positions [..., 22, 3] -> [..., 3, 3].
at::Tensor frame_matrix(const FrameJoint& f, const at::Tensor& pos) {
  return two_vector_frame(joint(pos, f.primary_to) - joint(pos, f.primary_from),
                          joint(pos, f.secondary_to) - joint(pos, f.secondary_from));
}

// Global rotation of a frame joint: F_current * F_rest^T, as a quaternion [..., 4].
at::Tensor frame_rotation(const FrameJoint& f, const at::Tensor& pos, const at::Tensor& offsets) {
  at::Tensor cur = frame_matrix(f, pos);
  at::Tensor rest = two_vector_frame(rest_vector(offsets, f.primary_from, f.primary_to),
                                     rest_vector(offsets, f.secondary_from, f.secondary_to));
  return matrix_to_quat(at::matmul(cur, rest.transpose(-1, -2)));
}

// Rest-pose joint positions from offsets [22, 3] -> [1, 22, 3].
at::Tensor rest_positions(const at::Tensor& offsets) {
  std::vector<at::Tensor> p(n_joints);
  for (int j = 0; j < n_joints; ++j) {
    p[j] = j == 0 ? at::zeros_like(offsets[0]) : p[joint_parents[j]] + offsets[j];
  }
  return at::stack(p).unsqueeze(0);
}

// Weight in [0, 1]: 0 below kTwistFadeStart, 1 above kTwistFadeEnd, smoothstep in between.
at::Tensor twist_weight(const at::Tensor& bend_angle) {
  at::Tensor x = ((bend_angle - kTwistFadeStart) / (kTwistFadeEnd - kTwistFadeStart)).clamp(0, 1);
  return x * x * (3 - 2 * x);
}

// Twist about the bone axis that turns the swung rest bend normal onto the current bend normal,
// faded by the bend angle. swung [..., 4] is the joint's global rotation before twisting.
at::Tensor hinge_twist(const HingeJoint& h, const at::Tensor& swung, const at::Tensor& pos,
                       const at::Tensor& offsets) {
  at::Tensor bone = joint(pos, h.child) - joint(pos, h.self);        // [..., 3]
  at::Tensor next = joint(pos, h.grandchild) - joint(pos, h.child);  // [..., 3]
  at::Tensor rest_bone = joint(offsets, h.child);                    // [..., 3]
  at::Tensor bend = at::tensor({h.bend_dir[0], h.bend_dir[1], h.bend_dir[2]}, pos.options());
  at::Tensor rest_normal = cross3(rest_bone, bend);
  at::Tensor swung_normal = quat_rotate(swung, rest_normal);  // [..., 3]
  at::Tensor normal = cross3(bone, next);
  at::Tensor axis = normalized(bone);
  at::Tensor angle =
      at::atan2(dot3(axis, cross3(swung_normal, normal)), dot3(swung_normal, normal));  // [...]
  at::Tensor bend_angle = at::atan2(at::linalg_vector_norm(normal, 2, {-1}), dot3(bone, next));
  at::Tensor faded = (angle * twist_weight(bend_angle)).unsqueeze(-1);
  return axis_angle_to_quat(axis * faded);
}

const HingeJoint* find_hinge(int j) {
  for (const HingeJoint& h : kHingeJoints)
    if (h.self == j) return &h;
  return nullptr;
}

const FrameJoint* find_frame(int j) {
  for (const FrameJoint& f : kFrameJoints)
    if (f.self == j) return &f;
  return nullptr;
}

// Global rotation [..., 4] of joint j with the single child c: the swing that turns the bone from
// its rest direction (under the parent's rotation) onto p[c] - p[j], then a hinge twist if any.
at::Tensor single_child_rotation(int j, int c, const at::Tensor& parent_global,
                                 const at::Tensor& pos, const at::Tensor& offsets) {
  at::Tensor swing =
      quat_between(quat_rotate(parent_global, joint(offsets, c)), joint(pos, c) - joint(pos, j));
  at::Tensor global = quat_multiply(swing, parent_global);
  if (const HingeJoint* h = find_hinge(j)) {
    global = quat_multiply(hinge_twist(*h, global, pos, offsets), global);
  }
  return global;
}

}  // namespace

at::Tensor local_to_global(const at::Tensor& rotations) {
  check_joints_last(rotations, 4, "local_to_global", "rotations");
  std::vector<at::Tensor> global(n_joints);
  global[0] = joint(rotations, 0);
  for (int j = 1; j < n_joints; ++j) {
    global[j] = quat_multiply(global[joint_parents[j]], joint(rotations, j));
  }
  return at::stack(global, -2);  // [..., 22, 4]
}

at::Tensor forward_kinematics(const at::Tensor& rotations, const at::Tensor& root_pos,
                              const at::Tensor& offsets) {
  check_joints_last(rotations, 4, "forward_kinematics", "rotations");
  check_joints_last(offsets, 3, "forward_kinematics", "offsets");
  if (root_pos.dim() < 1 || root_pos.size(-1) != 3) {
    throw InvalidArgument("forward_kinematics: expected root_pos of shape [..., 3], got " +
                          shape_str(root_pos));
  }
  at::Tensor global = local_to_global(rotations);  // [..., 22, 4]
  std::vector<at::Tensor> pos(n_joints);
  pos[0] = root_pos;
  for (int j = 1; j < n_joints; ++j) {
    const int p = joint_parents[j];
    pos[j] = pos[p] + quat_rotate(joint(global, p), joint(offsets, j));  // [..., 3]
  }
  return at::stack(at::broadcast_tensors(pos), -2);  // [..., 22, 3]
}

at::Tensor offsets_from_positions(const at::Tensor& positions) {
  if (positions.dim() != 3 || positions.size(0) < 1 || positions.size(1) != n_joints ||
      positions.size(2) != 3) {
    throw InvalidArgument(
        "offsets_from_positions: expected positions of shape [T >= 1, 22, 3], got " +
        shape_str(positions));
  }
  at::Tensor parents =
      at::tensor(std::vector<int64_t>(joint_parents.begin() + 1, joint_parents.end()), at::kLong);
  at::Tensor children = positions.narrow(1, 1, n_joints - 1);                          // [T, 21, 3]
  at::Tensor bones = children - positions.index_select(1, parents);                    // [T, 21, 3]
  at::Tensor lengths = std::get<0>(at::linalg_vector_norm(bones, 2, {-1}).median(0));  // [21]
  at::Tensor defaults = default_offsets().to(positions.scalar_type());
  at::Tensor dirs = normalized(defaults);                                              // [22, 3]
  at::Tensor scale = at::cat({at::zeros({1}, lengths.options()), lengths});            // [22]
  at::Tensor offsets = dirs * scale.unsqueeze(-1);
  // The children of a frame joint keep this motion's own layout: each child's median position in
  // the joint's current frame, placed in the rest frame of the default directions at this motion's
  // lengths, so that the frame's rotation reproduces all of them for a rigid motion.
  const auto children_of = joint_children();
  for (const FrameJoint& f : kFrameJoints) {
    at::Tensor current = frame_matrix(f, positions);                       // [T, 3, 3]
    at::Tensor rest = frame_matrix(f, rest_positions(offsets)).squeeze(0);   // [3, 3]
    for (int c : children_of[f.self]) {
      at::Tensor bone = joint(positions, c) - joint(positions, f.self);    // [T, 3]
      at::Tensor local = at::matmul(current.transpose(-1, -2), bone.unsqueeze(-1)).squeeze(-1);
      at::Tensor typical = std::get<0>(local.median(0));                   // [3] in frame axes
      offsets[c].copy_(at::matmul(rest, typical));
    }
  }
  return offsets;
}

at::Tensor rotations_from_positions(const at::Tensor& positions, const at::Tensor& offsets) {
  check_joints_last(positions, 3, "rotations_from_positions", "positions");
  check_joints_last(offsets, 3, "rotations_from_positions", "offsets");
  at::Tensor pos = positions.to(at::kDouble);
  at::Tensor off = offsets.to(at::kDouble);
  const auto children = joint_children();
  std::vector<int64_t> batch(pos.sizes().begin(), pos.sizes().end() - 2);
  at::Tensor ident = quat_identity(batch, pos.options());  // [..., 4]
  std::vector<at::Tensor> global(n_joints), local(n_joints);
  for (int j = 0; j < n_joints; ++j) {
    const at::Tensor parent_global = j == 0 ? ident : global[joint_parents[j]];
    if (children[j].empty()) {
      global[j] = parent_global;
      local[j] = ident;
      continue;
    }
    if (const FrameJoint* f = find_frame(j)) {
      global[j] = frame_rotation(*f, pos, off);
    } else if (children[j].size() == 1) {
      global[j] = single_child_rotation(j, children[j][0], parent_global, pos, off);
    } else {
      throw std::logic_error("rotations_from_positions: joint " + std::string(joint_names[j]) +
                             " has several children but no frame definition");
    }
    local[j] = quat_multiply(quat_conjugate(parent_global), global[j]);  // [..., 4]
  }
  return at::stack(at::broadcast_tensors(local), -2).to(positions.scalar_type());  // [..., 22, 4]
}

at::Tensor root_facing(const at::Tensor& positions) {
  check_joints_last(positions, 3, "root_facing", "positions");
  at::Tensor across = (joint(positions, r_hip) - joint(positions, l_hip)) +
                      (joint(positions, r_shoulder) - joint(positions, l_shoulder));  // [..., 3]
  // forward = up x across with up = +Y: (across_z, 0, -across_x).
  at::Tensor fx = across.select(-1, 2);
  at::Tensor fz = -across.select(-1, 0);
  at::Tensor forward = at::stack({fx, at::zeros_like(fx), fz}, -1);
  at::Tensor len = at::linalg_vector_norm(forward, 2, {-1}, true);
  at::Tensor plus_z = at::zeros_like(forward);
  plus_z.select(-1, 2).fill_(1);
  // A degenerate pose (hips and shoulders along Y) faces +Z.
  return at::where(len < 1e-9, plus_z, forward / len.clamp_min(1e-9));
}

}  // namespace hitmm
