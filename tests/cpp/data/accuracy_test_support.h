// Hand-made two-person poses and a tiny data folder of handshakes, for the tests of the
// interaction-accuracy metric and the contact benchmark.
#pragma once
#include <unistd.h>

#include <ATen/ATen.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/motion/interaction.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm::test {

// The default rest pose (T-pose) standing on y = 0 with its pelvis at (x, z), turned by `yaw`
// about +Y from facing +Z: [22, 3] float.
inline at::Tensor standing(double x, double z, double yaw) {
  const auto offsets = default_offsets();  // [22, 3]
  auto p = at::zeros({n_joints, 3});
  for (int j = 1; j < n_joints; ++j) p[j] = p[joint_parents[j]] + offsets[j];
  p.select(1, 1).sub_(p.select(1, 1).min());
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto out = p.clone();
  out.select(1, 0).copy_(p.select(1, 0) * c + p.select(1, 2) * s);
  out.select(1, 2).copy_(p.select(1, 2) * c - p.select(1, 0) * s);
  out.select(1, 0).add_(x);
  out.select(1, 2).add_(z);
  return out;
}

// Person 1 at the origin facing +Z, person 2 `distance` ahead facing it, held for T frames:
// [2, T, 22, 3].
inline at::Tensor face_to_face(int64_t T, double distance = 1.0) {
  return at::stack({standing(0, 0, 0), standing(0, distance, M_PI)}).unsqueeze(1).repeat({1, T, 1, 1}).contiguous();
}

// Both right wrists moved to (±gap/2, height, distance/2) on frames [from, to).
inline at::Tensor hands_meet(at::Tensor joints, int64_t from, int64_t to, double height, double gap = 0.0) {
  const double z = 0.5 * (joints[1][0][pelvis][2].item<double>() + joints[0][0][pelvis][2].item<double>());
  for (int p = 0; p < 2; ++p) {
    auto w = joints[p].slice(0, from, to).select(1, r_wrist);  // [n, 3]
    w.select(1, 0).fill_(p == 0 ? -0.5 * gap : 0.5 * gap);
    w.select(1, 1).fill_(height);
    w.select(1, 2).fill_(z);
  }
  return joints;
}

// A folder of three handshakes (right hands meeting on frames 20-39 at 0.98, 1.00 and 1.02 m) and
// one wave without contacts, in the layout `hitmm synth` writes.
inline std::string handshake_folder() {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("hitmm_accuracy_data_" + std::to_string(::getpid()));
  if (fs::exists(root / "kinds.tsv")) return root.string();
  const double heights[3] = {0.98, 1.00, 1.02};
  std::string kinds, contacts, ids;
  for (int i = 0; i < 4; ++i) {
    const std::string id = "clip" + std::to_string(i);
    const bool wave = i == 3;
    auto joints = face_to_face(60);
    if (!wave) joints = hands_meet(joints, 20, 40, heights[i]);
    const std::string caption = wave ? "one person waves and the other waves back" : "two people shake hands";
    write_interhuman_clip(root.string(), id, Interaction::from_joints(joints, caption), {caption});
    kinds += id + "\t" + (wave ? "wave" : "handshake") + "\n";
    if (!wave) contacts += id + "\thandshake\t21\t21\t20\t39\n";
    ids += id + "\n";
  }
  write_file_atomic((root / "contacts.tsv").string(), contacts);
  for (const char* split : {"train.txt", "val.txt", "test.txt"}) write_file_atomic((root / split).string(), ids);
  write_file_atomic((root / "ignore_list.txt").string(), "");
  write_file_atomic((root / "kinds.tsv").string(), kinds);
  return root.string();
}

}  // namespace hitmm::test
