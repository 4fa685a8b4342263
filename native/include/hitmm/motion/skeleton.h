// The 22-joint skeleton in SMPL order, as InterHuman and HumanML3D use it.
#pragma once
#include <array>
#include <string>

#include <ATen/core/Tensor.h>

namespace hitmm {

constexpr int n_joints = 22;

enum Joint : int {
  pelvis = 0, l_hip = 1, r_hip = 2, spine1 = 3, l_knee = 4, r_knee = 5, spine2 = 6,
  l_ankle = 7, r_ankle = 8, spine3 = 9, l_foot = 10, r_foot = 11, neck = 12, l_collar = 13,
  r_collar = 14, head = 15, l_shoulder = 16, r_shoulder = 17, l_elbow = 18, r_elbow = 19,
  l_wrist = 20, r_wrist = 21,
};

// parent of each joint; -1 for the root (pelvis). A parent always has a smaller index.
extern const std::array<int, n_joints> joint_parents;
extern const std::array<const char*, n_joints> joint_names;
// joint_mirror[j] is the joint that j becomes under a left/right mirror (l_hip <-> r_hip, ...).
extern const std::array<int, n_joints> joint_mirror;

// Default rest pose: offsets of each joint from its parent, metres, Y-up, facing +Z, left side
// at +X, arms out in a T-pose. [22, 3] float32; row 0 (root) is zero.
at::Tensor default_offsets();

// Bone lengths |offset| of a rest pose [22, 3] -> [22].
at::Tensor bone_lengths(const at::Tensor& offsets);

}  // namespace hitmm
