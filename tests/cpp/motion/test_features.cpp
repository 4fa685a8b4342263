#include <gtest/gtest.h>

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/normalizer.h"
#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"
#include "../test_support.h"

namespace hitmm {
namespace {

double max_abs(const at::Tensor& a, const at::Tensor& b) {
  return (a.to(at::kDouble) - b.to(at::kDouble)).abs().max().item<double>();
}

TEST(Features, EncodeDecodeRecoversPositions) {
  auto positions = test::smooth_motion(40, 1);
  auto frame = canonical_frame(positions);
  auto canonical = to_canonical(positions, frame);
  auto rotations = rotations_from_positions(canonical, default_offsets());
  auto features = encode_features(canonical, rotations);
  ASSERT_EQ(features.sizes(), (at::IntArrayRef{39, n_feature_dims}));
  auto decoded = decode_features(features);
  ASSERT_EQ(decoded.positions.sizes(), (at::IntArrayRef{40, n_joints, 3}));
  EXPECT_LT(max_abs(decoded.positions, canonical), 1e-5);
  EXPECT_LT(max_abs(from_canonical(decoded.positions, frame), positions), 1e-5);
}

TEST(Features, DecodedRotationsMatchTheEncodedOnes) {
  auto positions = test::smooth_motion(20, 2);
  auto rotations = rotations_from_positions(positions, default_offsets());
  auto decoded = decode_features(encode_features(positions, rotations));
  auto expected = quat_to_matrix(rotations.slice(0, 0, 19).slice(1, 1));
  auto got = quat_to_matrix(decoded.rotations.slice(0, 0, 19).slice(1, 1));
  EXPECT_LT(max_abs(expected, got), 1e-5);
}

TEST(Features, CanonicalFrameFloorOriginAndFacing) {
  auto positions = test::smooth_motion(30, 3, 1.1, 1.2, 2.0) + at::tensor({0.0f, 0.4f, 0.0f});
  auto c = to_canonical(positions, canonical_frame(positions));
  EXPECT_NEAR(c.select(-1, 1).min().item<double>(), 0.0, 1e-6);
  EXPECT_NEAR(c[0][pelvis][0].item<double>(), 0.0, 1e-6);
  EXPECT_NEAR(c[0][pelvis][2].item<double>(), 0.0, 1e-6);
  auto across = c[0][r_hip] - c[0][l_hip];  // facing +Z means across points to -X
  EXPECT_LT(across[0].item<double>(), 0.0);
  EXPECT_NEAR(across[2].item<double>(), 0.0, 1e-6);
}

TEST(Features, YupZupRoundTrip) {
  auto p = at::randn({5, 22, 3}, at::make_generator<at::CPUGeneratorImpl>(4));
  EXPECT_LT(max_abs(yup_to_zup(zup_to_yup(p)), p), 1e-7);
  auto up = zup_to_yup(at::tensor({0.0f, 0.0f, 1.0f}));  // Z-up's up becomes +Y
  EXPECT_NEAR(up[1].item<double>(), 1.0, 1e-7);
}

TEST(Features, FootContactsFollowTheThresholds) {
  auto p = at::zeros({4, n_joints, 3});
  p.select(1, l_ankle).select(-1, 1).fill_(0.10);   // low and still: contact
  p.select(1, l_foot).select(-1, 1).fill_(0.08);    // still but above 0.05: no contact
  p.select(1, r_ankle).select(-1, 1).fill_(0.05);
  p.select(1, r_ankle).select(-1, 2).copy_(at::arange(4, at::kFloat) * 0.05);  // moving: none
  p.select(1, r_foot).select(-1, 1).fill_(0.02);    // low and still: contact
  auto c = foot_contacts(p);
  ASSERT_EQ(c.sizes(), (at::IntArrayRef{3, 4}));
  EXPECT_TRUE(at::equal(c[0], at::tensor({1.0f, 0.0f, 0.0f, 1.0f})));
}

TEST(Features, MirrorTwiceIsIdentity) {
  auto positions = test::smooth_motion(25, 5);
  auto f = encode_features(positions, rotations_from_positions(positions, default_offsets()));
  EXPECT_LT(max_abs(mirror_features(mirror_features(f)), f), 1e-7);
  EXPECT_GT(max_abs(mirror_features(f), f), 1e-2);
}

TEST(Features, MirrorMatchesTheMirroredMotion) {
  auto positions = test::smooth_motion(25, 6);
  auto rotations = rotations_from_positions(positions, default_offsets());
  auto mirrored = decode_features(mirror_features(encode_features(positions, rotations)));
  std::vector<int64_t> swap(joint_mirror.begin(), joint_mirror.end());
  auto expected = positions.index_select(1, at::tensor(swap)) * at::tensor({-1.0f, 1.0f, 1.0f});
  EXPECT_LT(max_abs(mirrored.positions, expected), 1e-5);
  // Local rotations mirror as M R M (M = diag(-1, 1, 1)), with left and right swapped.
  auto M = at::diag(at::tensor({-1.0f, 1.0f, 1.0f}));
  auto R = quat_to_matrix(rotations[3][l_elbow]);
  auto got = quat_to_matrix(mirrored.rotations[3][r_elbow]);
  EXPECT_LT(max_abs(got, M.matmul(R).matmul(M)), 1e-5);
}

TEST(Features, PairRelativeTransformRoundTrips) {
  auto joints = test::smooth_pair(30, 7);
  auto rotations = at::stack({rotations_from_positions(joints[0], default_offsets()),
                              rotations_from_positions(joints[1], default_offsets() * 0.9)});
  auto pair = encode_pair(joints, rotations);
  auto p1 = from_canonical(decode_features(pair.person1).positions, pair.frame);
  auto p2 = from_canonical(decode_features(pair.person2).positions, pair.frame);
  EXPECT_LT(max_abs(p1, joints[0]), 1e-5);
  EXPECT_LT(max_abs(p2, joints[1]), 1e-5);
  // Person 2 is in person 1's frame: frame-0 pelvis of person 1 at the origin, person 2 not.
  auto d1 = decode_features(pair.person1).positions, d2 = decode_features(pair.person2).positions;
  EXPECT_NEAR(d1[0][pelvis][0].item<double>(), 0.0, 1e-6);
  auto world_distance = (joints[0][0][pelvis] - joints[1][0][pelvis]).norm().item<double>();
  auto feature_distance = (d1[0][pelvis] - d2[0][pelvis]).norm().item<double>();
  EXPECT_NEAR(world_distance, feature_distance, 1e-5);
}

TEST(Features, BadShapesAreRefused) {
  EXPECT_THROW(encode_features(at::zeros({1, 22, 3}), at::zeros({1, 22, 4})), InvalidArgument);
  EXPECT_THROW(encode_features(at::zeros({5, 21, 3}), at::zeros({5, 22, 4})), InvalidArgument);
  EXPECT_THROW(decode_features(at::zeros({5, 263})), InvalidArgument);
  try {
    mirror_features(at::zeros({3, 10}));
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("262"), std::string::npos) << e.what();
  }
}

TEST(Normalizer, FitNormalizeDenormalize) {
  auto x = at::randn({100, 262}, at::make_generator<at::CPUGeneratorImpl>(8)) * 3 + 1;
  x.select(1, 5).fill_(2.0);  // a constant dimension
  auto n = Normalizer::fit(x);
  auto z = n.normalize(x);
  EXPECT_LT(z.mean(0).abs().max().item<double>(), 1e-4);
  EXPECT_LT(max_abs(n.denormalize(z), x), 1e-4);
  EXPECT_TRUE(at::isfinite(z).all().item<bool>());
}

TEST(Normalizer, SaveLoadAndBadFiles) {
  auto x = at::randn({50, 262}, at::make_generator<at::CPUGeneratorImpl>(9));
  auto n = Normalizer::fit(x);
  const std::string path = ::testing::TempDir() + "/hitmm_normalizer.json";
  n.save(path);
  auto m = Normalizer::load(path);
  EXPECT_LT(max_abs(n.mean(), m.mean()), 1e-6);
  EXPECT_LT(max_abs(n.std(), m.std()), 1e-6);
  EXPECT_THROW(Normalizer::from_json("{", "bad.json"), FormatError);
  EXPECT_THROW(Normalizer::from_json(R"({"format":"hitmm.normalizer","version":1,"dims":2,
                 "mean":[0,0],"std":[1,0]})", "zero.json"), FormatError);
  EXPECT_THROW(Normalizer::load(::testing::TempDir() + "/missing_normalizer.json"), IoError);
  EXPECT_THROW(n.normalize(at::zeros({3, 10})), InvalidArgument);
}

}  // namespace
}  // namespace hitmm
