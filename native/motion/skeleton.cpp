#include "hitmm/motion/skeleton.h"

#include <ATen/ATen.h>

#include <string>

#include "hitmm/core/errors.h"

namespace hitmm {

const std::array<int, n_joints> joint_parents = {-1, 0, 0, 0, 1,  2,  3,  4,  5,  6,  7,
                                                 8,  9, 9, 9, 12, 13, 14, 16, 17, 18, 19};

const std::array<const char*, n_joints> joint_names = {
    "pelvis",     "l_hip",      "r_hip",   "spine1",  "l_knee",  "r_knee",   "spine2",   "l_ankle",
    "r_ankle",    "spine3",     "l_foot",  "r_foot",  "neck",    "l_collar", "r_collar", "head",
    "l_shoulder", "r_shoulder", "l_elbow", "r_elbow", "l_wrist", "r_wrist"};

const std::array<int, n_joints> joint_mirror = {0,  2,  1,  3,  5,  4,  6,  8,  7,  9,  11,
                                                10, 12, 14, 13, 15, 17, 16, 19, 18, 21, 20};

namespace {

// Offsets of the left side and the centre line, parent -> child, metres. Derived from the
// approximate joint offsets of the SMPL neutral template (mean shape), then idealised:
//   - centre joints (spine, neck, head) have x = 0 so the skeleton is left/right symmetric;
//   - legs hang straight down: knee and ankle offsets are (0, -|SMPL offset|, 0)
//     (SMPL: knee (0.036, -0.379, -0.007) |0.381|, ankle (-0.015, -0.398, -0.043) |0.401|);
//   - the foot points forward: SMPL (0.026, -0.052, 0.121) with x dropped, rescaled to ~0.134;
//   - arms straight out along +X (T-pose): elbow (0.257, 0, 0), wrist (0.252, 0, 0).
// Collar and shoulder keep SMPL's values. Feet (foot joints) to head joint is ~1.50 m; with the
// skull above the head joint (~0.17 m) and the foot joint ~0.03 m above the floor, the standing
// height is ~1.70 m. The right side is the left side with x negated.
struct OffsetRow {
  double x, y, z;
};

constexpr std::array<OffsetRow, n_joints> kLeftAndCentreOffsets = {{
    {0.000, 0.000, 0.000},    // pelvis (root)
    {0.070, -0.091, -0.006},  // l_hip
    {0.070, -0.091, -0.006},  // r_hip (mirrored below)
    {0.000, 0.109, -0.027},   // spine1
    {0.000, -0.381, 0.000},   // l_knee
    {0.000, -0.381, 0.000},   // r_knee
    {0.000, 0.135, 0.001},    // spine2
    {0.000, -0.401, 0.000},   // l_ankle
    {0.000, -0.401, 0.000},   // r_ankle
    {0.000, 0.053, 0.025},    // spine3
    {0.000, -0.053, 0.123},   // l_foot
    {0.000, -0.053, 0.123},   // r_foot
    {0.000, 0.214, -0.043},   // neck
    {0.080, 0.120, -0.036},   // l_collar
    {0.080, 0.120, -0.036},   // r_collar
    {0.000, 0.065, 0.051},    // head
    {0.093, 0.031, -0.009},   // l_shoulder
    {0.093, 0.031, -0.009},   // r_shoulder
    {0.257, 0.000, 0.000},    // l_elbow
    {0.257, 0.000, 0.000},    // r_elbow
    {0.252, 0.000, 0.000},    // l_wrist
    {0.252, 0.000, 0.000},    // r_wrist
}};

bool is_right(int j) { return std::string(joint_names[j]).rfind("r_", 0) == 0; }

}  // namespace

at::Tensor default_offsets() {
  at::Tensor out = at::zeros({n_joints, 3}, at::kFloat);
  auto acc = out.accessor<float, 2>();
  for (int j = 0; j < n_joints; ++j) {
    const OffsetRow& r = kLeftAndCentreOffsets[j];
    acc[j][0] = static_cast<float>(is_right(j) ? -r.x : r.x);
    acc[j][1] = static_cast<float>(r.y);
    acc[j][2] = static_cast<float>(r.z);
  }
  return out;
}

at::Tensor bone_lengths(const at::Tensor& offsets) {
  if (offsets.dim() != 2 || offsets.size(0) != n_joints || offsets.size(1) != 3) {
    throw InvalidArgument("bone_lengths: expected offsets of shape [22, 3], got " +
                          std::string(c10::str(offsets.sizes())));
  }
  return at::linalg_vector_norm(offsets, 2, {-1});  // [22]
}

}  // namespace hitmm
