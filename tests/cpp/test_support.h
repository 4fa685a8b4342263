// Helpers shared by the C++ tests: seeded synthetic motions built with forward kinematics.
#pragma once
#include <string>

#include <ATen/ATen.h>

#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm::test {

inline std::string data_path(const std::string& relative) {
  return std::string(HITMM_TEST_DATA_DIR) + "/" + relative;
}

// A smooth random motion [T, 22, 3] of one person walking along a direction, from FK with the
// default offsets scaled by `scale`: joint angles are low-frequency sinusoids with seeded phases.
inline at::Tensor smooth_motion(int64_t T, uint64_t seed, double scale = 1.0, double heading = 0.0,
                                double start_x = 0.0) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(seed);
  auto amp = at::rand({n_joints, 3}, gen) * 0.6 - 0.3;                      // [22, 3] radians
  auto phase = at::rand({n_joints, 3}, gen) * 6.28;
  auto t = at::arange(T, at::kFloat).unsqueeze(1).unsqueeze(2) / 30.0;      // [T, 1, 1]
  auto aa = amp * at::sin(t * 2.5 + phase);                                 // [T, 22, 3]
  auto yaw = at::full({T}, heading, at::kFloat);
  aa.select(1, 0).zero_();
  auto local = axis_angle_to_quat(aa);                                      // [T, 22, 4]
  local.select(1, 0).copy_(quat_from_yaw(yaw));
  auto root = at::zeros({T, 3});
  root.select(1, 0).fill_(start_x);
  root.select(1, 1).fill_(0.95 * scale);
  root.select(1, 0).add_(at::arange(T, at::kFloat) * 0.02 * std::sin(heading));
  root.select(1, 2).add_(at::arange(T, at::kFloat) * 0.02 * std::cos(heading));
  return forward_kinematics(local, root, default_offsets() * scale);        // [T, 22, 3]
}

// Two persons facing each other about 1.2 m apart: [2, T, 22, 3].
inline at::Tensor smooth_pair(int64_t T, uint64_t seed) {
  auto a = smooth_motion(T, seed, 1.0, 0.3, -0.6);
  auto b = smooth_motion(T, seed + 1, 0.9, 0.3 + 3.14159, 0.6);
  return at::stack({a, b});
}

}  // namespace hitmm::test
