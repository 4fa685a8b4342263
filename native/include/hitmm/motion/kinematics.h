// Forward kinematics on the 22-joint skeleton, and local rotations recovered from positions.
// Convention: rotations[..., j] is joint j's rotation relative to its parent's frame (for the
// root, relative to the world); global[j] = global[parent] * local[j];
// pos[j] = pos[parent] + global[parent] * offsets[j].
#pragma once
#include <ATen/core/Tensor.h>

namespace hitmm {

// rotations [..., 22, 4] local quaternions, root_pos [..., 3], offsets [22, 3] (or [..., 22, 3])
// -> joint positions [..., 22, 3].
at::Tensor forward_kinematics(const at::Tensor& rotations, const at::Tensor& root_pos,
                              const at::Tensor& offsets);

// Global joint rotations [..., 22, 4] from local ones.
at::Tensor local_to_global(const at::Tensor& rotations);

// A rest pose with the default directions and this motion's bone lengths (median over frames):
// positions [T, 22, 3] -> offsets [22, 3]. For positions made by forward_kinematics from
// offsets O with default directions, returns O.
at::Tensor offsets_from_positions(const at::Tensor& positions);

// Local rotations that make forward_kinematics(rot, positions[..., 0, :], offsets) reproduce the
// positions when their bone lengths match offsets: positions [..., 22, 3] -> [..., 22, 4].
// Swing from each bone's direction; twist from neighbouring joints (the pelvis frame from hips and
// spine, the chest frame from collars and neck, a limb's twist from the bend plane of the joint
// below it, faded out as the limb straightens); leaf joints get the identity.
at::Tensor rotations_from_positions(const at::Tensor& positions, const at::Tensor& offsets);

// Facing direction on the ground plane from hips and shoulders (joints 2, 1, 17, 16):
// positions [..., 22, 3] -> unit [..., 3] with y = 0.
at::Tensor root_facing(const at::Tensor& positions);

}  // namespace hitmm
