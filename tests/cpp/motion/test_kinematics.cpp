#include <ATen/ATen.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "hitmm/core/errors.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double max_abs(const at::Tensor& t) { return t.abs().max().item<double>(); }

at::Tensor unit(const at::Tensor& v) { return v / at::linalg_vector_norm(v, 2, {-1}, true); }

at::Tensor vec3(double x, double y, double z) { return at::tensor({x, y, z}, at::kDouble); }

// Angle (radians) of the rotation between quaternions a and b [..., 4] -> [...].
at::Tensor quat_angle(const at::Tensor& a, const at::Tensor& b) {
  at::Tensor r = hitmm::quat_multiply(hitmm::quat_conjugate(a), b);
  return 2 * at::atan2(at::linalg_vector_norm(r.narrow(-1, 1, 3), 2, {-1}), r.select(-1, 0).abs());
}

// Random rotations [..., 4] about random axes by angles uniform in [min_angle, max_angle].
at::Tensor random_rotations(at::IntArrayRef batch, double min_angle, double max_angle) {
  std::vector<int64_t> shape(batch.begin(), batch.end());
  std::vector<int64_t> vshape = shape;
  vshape.push_back(3);
  shape.push_back(1);
  at::Tensor axes = unit(at::randn(vshape, at::kDouble));
  at::Tensor angles = min_angle + at::rand(shape, at::kDouble) * (max_angle - min_angle);
  return hitmm::axis_angle_to_quat(axes * angles);
}

// Rotations [T, 4] about random axes perpendicular to `bone` [3] (pure swings of that bone).
at::Tensor random_swings(int64_t t, const at::Tensor& bone, double max_angle) {
  at::Tensor axes = unit(at::linalg_cross(bone.expand({t, 3}), at::randn({t, 3}, at::kDouble)));
  return hitmm::axis_angle_to_quat(axes * at::rand({t, 1}, at::kDouble) * max_angle);
}

// Rotations [T, 4] about a fixed axis [3] by angles uniform in [lo, hi].
at::Tensor random_hinge(int64_t t, const at::Tensor& axis, double lo, double hi) {
  at::Tensor angles = lo + at::rand({t, 1}, at::kDouble) * (hi - lo);
  return hitmm::axis_angle_to_quat(unit(axis).expand({t, 3}) * angles);
}

at::Tensor rest_positions(const at::Tensor& offsets) {
  at::Tensor rot = hitmm::quat_identity({hitmm::n_joints}, offsets.options());
  return hitmm::forward_kinematics(rot, at::zeros({3}, offsets.options()), offsets);
}

// A random pose sequence [T, 22, 4]: every joint up to max_angle, the root any rotation.
at::Tensor random_pose(int64_t t, double max_angle) {
  at::Tensor rot = random_rotations({t, hitmm::n_joints}, 0.0, max_angle);
  rot.select(1, 0).copy_(random_rotations({t}, 0.0, kPi));
  return rot;
}

bool starts_with(const char* s, const char* prefix) { return std::string(s).rfind(prefix, 0) == 0; }

}  // namespace

TEST(Skeleton, ParentsPrecedeChildren) {
  EXPECT_EQ(hitmm::joint_parents[0], -1);
  for (int j = 1; j < hitmm::n_joints; ++j) {
    EXPECT_GE(hitmm::joint_parents[j], 0) << j;
    EXPECT_LT(hitmm::joint_parents[j], j) << j;
  }
  EXPECT_STREQ(hitmm::joint_names[hitmm::l_wrist], "l_wrist");
  EXPECT_STREQ(hitmm::joint_names[hitmm::head], "head");
  EXPECT_EQ(hitmm::joint_parents[hitmm::head], hitmm::neck);
  EXPECT_EQ(hitmm::joint_parents[hitmm::l_shoulder], hitmm::l_collar);
}

TEST(Skeleton, MirrorIsInvolutionAndSwapsSides) {
  for (int j = 0; j < hitmm::n_joints; ++j) {
    const int m = hitmm::joint_mirror[j];
    EXPECT_EQ(hitmm::joint_mirror[m], j) << hitmm::joint_names[j];
    const char* name = hitmm::joint_names[j];
    const std::string mirrored = hitmm::joint_names[m];
    if (starts_with(name, "l_")) {
      EXPECT_EQ(mirrored, "r_" + std::string(name + 2));
    } else if (starts_with(name, "r_")) {
      EXPECT_EQ(mirrored, "l_" + std::string(name + 2));
    } else {
      EXPECT_EQ(m, j) << name;
    }
    // Mirroring keeps the tree: the mirror of the parent is the parent of the mirror.
    if (j > 0) EXPECT_EQ(hitmm::joint_mirror[hitmm::joint_parents[j]], hitmm::joint_parents[m]);
  }
}

TEST(Skeleton, DefaultOffsetsAreASymmetricTPose) {
  at::Tensor off = hitmm::default_offsets();
  ASSERT_EQ(off.sizes(), (std::vector<int64_t>{22, 3}));
  EXPECT_EQ(off.scalar_type(), at::kFloat);
  EXPECT_EQ(max_abs(off.select(0, 0)), 0.0);
  // Left/right symmetric: offsets[mirror[j]] = offsets[j] with x negated.
  at::Tensor mirror =
      at::tensor(std::vector<int64_t>(hitmm::joint_mirror.begin(), hitmm::joint_mirror.end()));
  at::Tensor flip_x = at::tensor({-1.0f, 1.0f, 1.0f});
  EXPECT_LT(max_abs(off.index_select(0, mirror) - off * flip_x), 1e-7);
  at::Tensor rest = rest_positions(off);
  // Arms straight out along +-X, left at +X.
  for (int j : {hitmm::l_elbow, hitmm::l_wrist}) {
    EXPECT_GT(off[j][0].item<float>(), 0.2f);
    EXPECT_EQ(off[j][1].item<float>(), 0.0f);
    EXPECT_EQ(off[j][2].item<float>(), 0.0f);
  }
  EXPECT_GT(rest[hitmm::l_wrist][0].item<float>(), 0.6f);
  EXPECT_GT(rest[hitmm::l_hip][0].item<float>(), 0.05f);
  // Legs straight down, feet forward.
  for (int j : {hitmm::l_knee, hitmm::l_ankle}) {
    EXPECT_LT(off[j][1].item<float>(), -0.3f);
    EXPECT_EQ(off[j][0].item<float>(), 0.0f);
    EXPECT_EQ(off[j][2].item<float>(), 0.0f);
  }
  EXPECT_GT(off[hitmm::l_foot][2].item<float>(), 0.1f);
  // Foot joints to head joint ~1.5 m: a standing height of ~1.7 m with the skull.
  const float span = (rest[hitmm::head][1] - rest[hitmm::l_foot][1]).item<float>();
  EXPECT_GT(span, 1.45f);
  EXPECT_LT(span, 1.55f);
}

TEST(Skeleton, BoneLengthsAreOffsetNorms) {
  at::Tensor off = hitmm::default_offsets();
  at::Tensor len = hitmm::bone_lengths(off);
  ASSERT_EQ(len.sizes(), (std::vector<int64_t>{22}));
  EXPECT_EQ(len[0].item<float>(), 0.0f);
  EXPECT_NEAR(len[hitmm::l_elbow].item<float>(), 0.257f, 1e-6);
  EXPECT_NEAR(len[hitmm::l_hip].item<float>(),
              std::sqrt(0.07 * 0.07 + 0.091 * 0.091 + 0.006 * 0.006), 1e-6);
  EXPECT_LT(max_abs(len - hitmm::bone_lengths(off * -1)), 1e-7);
  EXPECT_THROW(hitmm::bone_lengths(at::zeros({21, 3})), hitmm::InvalidArgument);
}

TEST(Kinematics, DefaultPoseFacesPlusZ) {
  at::Tensor rest = rest_positions(hitmm::default_offsets());
  at::Tensor facing = hitmm::root_facing(rest);
  ASSERT_EQ(facing.sizes(), (std::vector<int64_t>{3}));
  EXPECT_LT(max_abs(facing - at::tensor({0.0f, 0.0f, 1.0f})), 1e-6);
  // Yawing the root by theta turns the facing to (sin theta, 0, cos theta).
  at::Tensor yaw = at::linspace(-3.0, 3.0, 13, at::kDouble);
  at::Tensor rot = hitmm::quat_identity({13, 22}, at::kDouble);
  rot.select(1, 0).copy_(hitmm::quat_from_yaw(yaw));
  at::Tensor pos = hitmm::forward_kinematics(rot, at::zeros({13, 3}, at::kDouble),
                                             hitmm::default_offsets().to(at::kDouble));
  at::Tensor expected = at::stack({at::sin(yaw), at::zeros_like(yaw), at::cos(yaw)}, -1);
  EXPECT_LT(max_abs(hitmm::root_facing(pos) - expected), 1e-6);
}

TEST(Kinematics, IdentityRotationsGiveRestPose) {
  at::Tensor off = hitmm::default_offsets().to(at::kDouble);
  at::Tensor root = vec3(0.3, 0.9, -1.2);
  at::Tensor pos = hitmm::forward_kinematics(hitmm::quat_identity({4, 22}, at::kDouble),
                                             root.expand({4, 3}), off);
  ASSERT_EQ(pos.sizes(), (std::vector<int64_t>{4, 22, 3}));
  for (int j = 0; j < hitmm::n_joints; ++j) {
    at::Tensor expected = root.clone();
    for (int k = j; k > 0; k = hitmm::joint_parents[k]) expected += off[k];
    EXPECT_LT(max_abs(pos.select(1, j) - expected), 1e-12) << hitmm::joint_names[j];
  }
}

TEST(Kinematics, GlobalRotationsComposeAlongTheChain) {
  at::manual_seed(20);
  at::Tensor rot = random_pose(10, kPi);
  at::Tensor global = hitmm::local_to_global(rot);
  at::Tensor expected = rot.select(1, hitmm::pelvis);
  for (int j : {hitmm::spine1, hitmm::spine2, hitmm::spine3, hitmm::l_collar, hitmm::l_shoulder,
                hitmm::l_elbow, hitmm::l_wrist}) {
    expected = hitmm::quat_multiply(expected, rot.select(1, j));
  }
  EXPECT_LT(max_abs(global.select(1, hitmm::l_wrist) - expected), 1e-12);
  // A single rotated elbow moves only the wrist, about the elbow.
  at::Tensor off = hitmm::default_offsets().to(at::kDouble);
  at::Tensor one = hitmm::quat_identity({22}, at::kDouble);
  one.select(0, hitmm::l_elbow).copy_(hitmm::axis_angle_to_quat(vec3(0.0, -kPi / 2, 0.0)));
  at::Tensor pos = hitmm::forward_kinematics(one, at::zeros({3}, at::kDouble), off);
  at::Tensor rest = rest_positions(off);
  at::Tensor forearm = pos[hitmm::l_wrist] - pos[hitmm::l_elbow];
  const double forearm_len = off[hitmm::l_wrist][0].item<double>();
  EXPECT_LT(max_abs(forearm - vec3(0.0, 0.0, forearm_len)), 1e-12);  // bent forward (+Z)
  EXPECT_LT(max_abs(pos.narrow(0, 0, hitmm::l_wrist) - rest.narrow(0, 0, hitmm::l_wrist)), 1e-12);
}

TEST(Kinematics, PerBatchOffsetsBroadcast) {
  at::manual_seed(21);
  at::Tensor rot = random_pose(6, kPi / 2).reshape({2, 3, 22, 4});
  at::Tensor root = at::randn({2, 3, 3}, at::kDouble);
  at::Tensor off = hitmm::default_offsets().to(at::kDouble);
  at::Tensor scales = at::tensor({1.0, 1.3}, at::kDouble).reshape({2, 1, 1, 1});
  at::Tensor per_batch = (off * scales).expand({2, 3, 22, 3});
  at::Tensor pos = hitmm::forward_kinematics(rot, root, per_batch);
  ASSERT_EQ(pos.sizes(), (std::vector<int64_t>{2, 3, 22, 3}));
  at::Tensor pos1 = hitmm::forward_kinematics(rot[1], root[1], off * 1.3);
  EXPECT_LT(max_abs(pos[1] - pos1), 1e-12);
  // Root translations broadcast over the joints only; a shared root [3] broadcasts over frames.
  at::Tensor shared = hitmm::forward_kinematics(rot, vec3(1.0, 2.0, 3.0), off);
  ASSERT_EQ(shared.sizes(), (std::vector<int64_t>{2, 3, 22, 3}));
}

TEST(Kinematics, RotationsFromPositionsReproduceRandomFkMotion) {
  at::manual_seed(22);
  const int64_t t = 100;
  at::Tensor off = hitmm::default_offsets();
  at::Tensor rot = random_pose(t, kPi / 2).to(at::kFloat);
  at::Tensor root = at::randn({t, 3}) * 2;
  at::Tensor pos = hitmm::forward_kinematics(rot, root, off);  // [100, 22, 3]
  at::Tensor rec = hitmm::rotations_from_positions(pos, off);
  ASSERT_EQ(rec.sizes(), (std::vector<int64_t>{t, 22, 4}));
  EXPECT_EQ(rec.scalar_type(), at::kFloat);
  EXPECT_LT(max_abs(at::linalg_vector_norm(rec, 2, {-1}) - 1), 1e-5);
  at::Tensor again = hitmm::forward_kinematics(rec, pos.select(1, 0), off);
  EXPECT_LT(max_abs(again - pos), 1e-4);  // metres: well under 1 mm
  // The pelvis and chest frames are exact for rigid data.
  at::Tensor g = hitmm::local_to_global(rot), g_rec = hitmm::local_to_global(rec);
  for (int j : {hitmm::pelvis, hitmm::spine3}) {
    EXPECT_LT(quat_angle(g.select(1, j), g_rec.select(1, j)).max().item<double>(), 1e-3)
        << hitmm::joint_names[j];
  }
  // Leaves carry no rotation.
  for (int j : {hitmm::head, hitmm::l_wrist, hitmm::r_wrist, hitmm::l_foot, hitmm::r_foot}) {
    EXPECT_LT(max_abs(rec.select(1, j) - hitmm::quat_identity({t})), 1e-7);
  }
}

TEST(Kinematics, RotationsFromPositionsKeepBatchShape) {
  at::manual_seed(23);
  at::Tensor off = hitmm::default_offsets().to(at::kDouble) * 1.1;
  at::Tensor rot = random_pose(12, kPi / 2).reshape({2, 6, 22, 4});
  at::Tensor pos = hitmm::forward_kinematics(rot, at::randn({2, 6, 3}, at::kDouble), off);
  at::Tensor rec = hitmm::rotations_from_positions(pos, off);
  ASSERT_EQ(rec.sizes(), (std::vector<int64_t>{2, 6, 22, 4}));
  EXPECT_EQ(rec.scalar_type(), at::kDouble);
  EXPECT_LT(max_abs(hitmm::forward_kinematics(rec, pos.select(-2, 0), off) - pos), 1e-9);
  at::Tensor single = hitmm::rotations_from_positions(pos[1][4], off);
  ASSERT_EQ(single.sizes(), (std::vector<int64_t>{22, 4}));
  EXPECT_LT(max_abs(single - rec[1][4]), 1e-12);
}

TEST(Kinematics, RestPoseGivesIdentityRotations) {
  at::Tensor off = hitmm::default_offsets().to(at::kDouble);
  at::Tensor rec = hitmm::rotations_from_positions(rest_positions(off) + 0.5, off);
  EXPECT_LT(quat_angle(rec, hitmm::quat_identity({22}, at::kDouble)).max().item<double>(), 1e-9);
}

// Swings, hinges bent past the twist fade and free hips/shoulders are recovered exactly.
TEST(Kinematics, RecoversRotationsOfAHingedPose) {
  at::manual_seed(24);
  const int64_t t = 60;
  at::Tensor off = hitmm::default_offsets().to(at::kDouble);
  at::Tensor rot = hitmm::quat_identity({t, 22}, at::kDouble);
  auto set = [&](int j, const at::Tensor& q) { rot.select(1, j).copy_(q); };
  set(hitmm::pelvis, random_rotations({t}, 0.0, kPi));
  set(hitmm::spine3, random_rotations({t}, 0.0, kPi / 3));
  for (int j : {hitmm::l_hip, hitmm::r_hip, hitmm::l_shoulder, hitmm::r_shoulder}) {
    set(j, random_rotations({t}, 0.0, kPi / 2));
  }
  const std::vector<std::pair<int, int>> swing_joints = {
      {hitmm::spine1, hitmm::spine2},       {hitmm::spine2, hitmm::spine3},
      {hitmm::neck, hitmm::head},           {hitmm::l_collar, hitmm::l_shoulder},
      {hitmm::r_collar, hitmm::r_shoulder}, {hitmm::l_ankle, hitmm::l_foot},
      {hitmm::r_ankle, hitmm::r_foot}};
  for (const auto& [j, child] : swing_joints) set(j, random_swings(t, off[child], kPi / 4));
  set(hitmm::l_knee, random_hinge(t, vec3(1, 0, 0), 30 * kDeg, 120 * kDeg));
  set(hitmm::r_knee, random_hinge(t, vec3(1, 0, 0), 30 * kDeg, 120 * kDeg));
  set(hitmm::l_elbow, random_hinge(t, vec3(0, -1, 0), 30 * kDeg, 120 * kDeg));
  set(hitmm::r_elbow, random_hinge(t, vec3(0, 1, 0), 30 * kDeg, 120 * kDeg));
  at::Tensor pos = hitmm::forward_kinematics(rot, at::randn({t, 3}, at::kDouble), off);
  at::Tensor rec = hitmm::rotations_from_positions(pos, off);
  for (int j = 0; j < hitmm::n_joints; ++j) {
    EXPECT_LT(quat_angle(rec.select(1, j), rot.select(1, j)).max().item<double>(), 1e-6)
        << hitmm::joint_names[j];
  }
}

TEST(Kinematics, RecoversBoneDirectionsOfNonRigidPositions) {
  at::manual_seed(25);
  const int64_t t = 40;
  at::Tensor off = hitmm::default_offsets().to(at::kDouble);
  at::Tensor len = hitmm::bone_lengths(off);
  std::vector<at::Tensor> p(hitmm::n_joints);
  p[0] = at::randn({t, 3}, at::kDouble);
  for (int j = 1; j < hitmm::n_joints; ++j) {
    p[j] = p[hitmm::joint_parents[j]] + unit(at::randn({t, 3}, at::kDouble)) * len[j];
  }
  at::Tensor pos = at::stack(p, 1);  // [T, 22, 3], bone lengths of off, any directions
  at::Tensor again =
      hitmm::forward_kinematics(hitmm::rotations_from_positions(pos, off), pos.select(1, 0), off);
  for (int j = 1; j < hitmm::n_joints; ++j) {
    // Siblings' directions under the pelvis and chest frames cannot all be met.
    if (j == hitmm::l_hip || j == hitmm::r_hip || j == hitmm::l_collar || j == hitmm::r_collar) {
      continue;
    }
    const int par = hitmm::joint_parents[j];
    at::Tensor want = unit(pos.select(1, j) - pos.select(1, par));
    at::Tensor got = unit(again.select(1, j) - again.select(1, par));
    EXPECT_LT(max_abs(got - want), 1e-9) << hitmm::joint_names[j];
  }
}

TEST(Kinematics, OffsetsFromPositionsRecoversScaledOffsets) {
  at::manual_seed(26);
  const int64_t t = 31;
  at::Tensor scale = 0.8 + 0.4 * at::rand({22, 1});
  at::Tensor off = hitmm::default_offsets() * scale;
  at::Tensor pos =
      hitmm::forward_kinematics(random_pose(t, kPi / 2).to(at::kFloat), at::randn({t, 3}), off);
  // A few corrupted frames do not move the median.
  pos.narrow(0, 0, 5).mul_(1.7);
  at::Tensor est = hitmm::offsets_from_positions(pos);
  ASSERT_EQ(est.sizes(), (std::vector<int64_t>{22, 3}));
  EXPECT_EQ(est.scalar_type(), at::kFloat);
  EXPECT_LT(max_abs(est - off), 1e-5);
  EXPECT_EQ(max_abs(est[0]), 0.0);
  EXPECT_THROW(hitmm::offsets_from_positions(pos[0]), hitmm::InvalidArgument);
}

// A left arm, twisted 40 degrees about its own axis, bends its elbow 0 -> 100 -> 0 degrees.
// Straight, the twist cannot be seen; it fades in with the bend without jumps.
TEST(Kinematics, TwistFadesInSmoothlyAsTheArmBends) {
  const int64_t t = 401;
  at::Tensor off = hitmm::default_offsets().to(at::kDouble);
  at::Tensor frame = at::arange(t, at::kDouble);
  at::Tensor bend = 100 * kDeg * (1 - (frame - 200).abs() / 200).unsqueeze(-1);  // [T, 1]
  at::Tensor rot = hitmm::quat_identity({t, 22}, at::kDouble);
  at::Tensor twist = hitmm::axis_angle_to_quat(vec3(40 * kDeg, 0, 0));
  rot.select(1, hitmm::l_shoulder).copy_(twist.expand({t, 4}));
  rot.select(1, hitmm::l_elbow).copy_(hitmm::axis_angle_to_quat(vec3(0, -1, 0) * bend));
  at::Tensor pos = hitmm::forward_kinematics(rot, at::zeros({t, 3}, at::kDouble), off);
  at::Tensor rec = hitmm::rotations_from_positions(pos, off);
  EXPECT_LT(max_abs(hitmm::forward_kinematics(rec, pos.select(1, 0), off) - pos), 1e-9);
  at::Tensor step = quat_angle(rec.narrow(0, 1, t - 1), rec.narrow(0, 0, t - 1));  // [T-1, 22]
  EXPECT_LT(step.max().item<double>(), 3 * kDeg);
  at::Tensor shoulder = rec.select(1, hitmm::l_shoulder);
  // Straight: no twist. Bent past the fade: the full twist.
  EXPECT_LT(quat_angle(shoulder[0], hitmm::quat_identity({}, at::kDouble)).item<double>(), 1e-9);
  EXPECT_LT(quat_angle(shoulder[t - 1], hitmm::quat_identity({}, at::kDouble)).item<double>(),
            1e-9);
  EXPECT_LT(quat_angle(shoulder[200], twist).item<double>(), 1e-9);
  EXPECT_LT(quat_angle(shoulder.narrow(0, 100, 201), twist.expand({201, 4})).max().item<double>(),
            1e-9);
}

TEST(Kinematics, WrongShapesThrowInvalidArgument) {
  at::Tensor off = hitmm::default_offsets();
  EXPECT_THROW(hitmm::forward_kinematics(at::zeros({5, 21, 4}), at::zeros({5, 3}), off),
               hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::forward_kinematics(hitmm::quat_identity({5, 22}), at::zeros({5, 2}), off),
               hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::forward_kinematics(hitmm::quat_identity({5, 22}), at::zeros({5, 3}),
                                         at::zeros({22, 4})),
               hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::local_to_global(at::zeros({22, 3})), hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::rotations_from_positions(at::zeros({5, 22, 4}), off), hitmm::InvalidArgument);
  EXPECT_THROW(hitmm::root_facing(at::zeros({20, 3})), hitmm::InvalidArgument);
  try {
    hitmm::rotations_from_positions(at::zeros({5, 21, 3}), off);
    FAIL() << "expected InvalidArgument";
  } catch (const hitmm::InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("[..., 22, 3]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[5, 21, 3]"), std::string::npos) << msg;
  }
}
