// One person's motion as the contact refinement edits it: joint positions and global rotations in
// double, frame by frame, with the two operations that move joints while keeping bone lengths and
// keeping rotations and positions consistent: a rigid shift of the whole body, and two-bone IK of
// a limb (hip-knee-ankle, shoulder-elbow-wrist) with the joint below it following rigidly.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <ATen/core/Tensor.h>

#include "refine_math.h"

namespace hitmm::refine {

constexpr int kJoints = 22;

class Body {
 public:
  // joints [T, 22, 3], local rotations [T, 22, 4] (float), rest offsets [22, 3].
  Body(const at::Tensor& joints, const at::Tensor& rotations, const at::Tensor& offsets);

  int64_t n_frames() const { return T_; }
  V3& pos(int64_t t, int j) { return pos_[t * kJoints + j]; }
  V3 pos(int64_t t, int j) const { return pos_[t * kJoints + j]; }
  Quat global(int64_t t, int j) const { return global_[t * kJoints + j]; }
  // The bone from j's parent to j in frame t.
  double bone_length(int64_t t, int j) const;
  bool frame_changed(int64_t t) const { return changed_[t] != 0; }

  // Moves every joint of frame t by d.
  void shift(int64_t t, V3 d);
  // Two-bone IK: moves joint `end` of the chain root -> mid -> end (mid the child of root, end the
  // child of mid) to the reachable point nearest target; everything below `end` follows rigidly.
  // The mid joint (knee, elbow) bends only about its hinge, the normal of the limb's plane (the
  // plane through `pole` when the limb is straight), so a hinge stays a hinge; the root turns.
  void reach(int64_t t, int root, int mid, int end, V3 target, V3 pole);
  // Turns joint j so that its child c points at target (c keeps its distance from j).
  void aim(int64_t t, int j, int c, V3 target);

  // Writes the changed frames into joints [T, 22, 3] and local rotations [T, 22, 4]; the local
  // rotation of a joint is rewritten only where its global rotation changed.
  void write(at::Tensor& joints, at::Tensor& rotations) const;

 private:
  // Turns joint j (and everything below it) by the rotation that takes its child c from where it
  // is to direction `dir` from j; the global rotations by the swing that aligns the rest bone
  // (offset of c under j's rotation) with dir, so forward kinematics gives the new joints.
  void swing(int64_t t, int j, int c, V3 dir);
  // Turns joint j and everything below it about j: the positions by `positions`, the global
  // rotations by `globals` (world rotations; the same one when both agree on the bones).
  void turn(int64_t t, int j, Quat positions, Quat globals);

  int64_t T_;
  std::vector<V3> pos_;         // [T * 22]
  std::vector<Quat> global_;    // [T * 22]
  std::vector<uint32_t> turned_;  // [T] bit j: joint j's global rotation changed
  std::vector<uint8_t> changed_;  // [T] any joint moved
  std::array<V3, kJoints> offsets_;
};

}  // namespace hitmm::refine
