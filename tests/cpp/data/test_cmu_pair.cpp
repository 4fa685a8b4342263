#include <gtest/gtest.h>

#include <ATen/ATen.h>

#include "hitmm/data/cmu_pair.h"
#include "hitmm/motion/bvh.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/skeleton.h"
#include "../test_support.h"

namespace hitmm {
namespace {

const std::string a_path = test::data_path("cmu/20_07.bvh");
const std::string b_path = test::data_path("cmu/21_07.bvh");

TEST(CmuPair, ImportsAtThirtyFpsWithTheFloorAtZero) {
  auto in = import_cmu_pair(a_path, b_path);
  // 243 motion frames at 1/0.0083333 fps = 2.017 s -> 61 frames at 30 fps.
  EXPECT_EQ(in.n_frames(), 61);
  EXPECT_DOUBLE_EQ(in.fps, 30.0);
  EXPECT_NEAR(in.joints.select(-1, 1).min().item<double>(), 0.0, 1e-6);
  in.validate();
}

TEST(CmuPair, BoneLengthsAreRealisticAndSteady) {
  auto in = import_cmu_pair(a_path, b_path);
  for (int p = 0; p < 2; ++p) {
    auto j = in.joints[p];  // [T, 22, 3]
    auto bone = [&](int a, int b) { return (j.select(1, a) - j.select(1, b)).norm(2, -1); };
    // Adult ranges in metres: thigh and shin 0.30-0.55, upper arm 0.20-0.40, forearm 0.15-0.35.
    struct Limb { int a, b; double lo, hi; };
    const Limb limbs[] = {{l_hip, l_knee, 0.3, 0.55},       {l_knee, l_ankle, 0.3, 0.55},
                          {r_hip, r_knee, 0.3, 0.55},       {r_knee, r_ankle, 0.3, 0.55},
                          {l_shoulder, l_elbow, 0.2, 0.4},  {r_shoulder, r_elbow, 0.2, 0.4},
                          {l_elbow, l_wrist, 0.15, 0.35},   {r_elbow, r_wrist, 0.15, 0.35}};
    for (const auto& limb : limbs) {
      auto len = bone(limb.a, limb.b);
      EXPECT_GT(len.mean().item<double>(), limb.lo) << joint_names[limb.a] << "-" << joint_names[limb.b];
      EXPECT_LT(len.mean().item<double>(), limb.hi) << joint_names[limb.a] << "-" << joint_names[limb.b];
      EXPECT_LT((len.max() - len.min()).item<double>(), 0.01) << joint_names[limb.a];
    }
    // The head joint sits at the base of the skull: 1.2-1.8 m above the ankles when standing.
    auto standing = (j.select(1, head).select(-1, 1) - j.select(1, l_ankle).select(-1, 1)).mean();
    EXPECT_GT(standing.item<double>(), 1.2);
    EXPECT_LT(standing.item<double>(), 1.8);
  }
}

TEST(CmuPair, RootDistanceMatchesTheBvhFiles) {
  auto in = import_cmu_pair(a_path, b_path);
  auto a = read_bvh(a_path).global_positions(), b = read_bvh(b_path).global_positions();
  const double unit = CmuPairOptions{}.metres_per_unit;
  for (int64_t k = 0; k < in.n_frames(); ++k) {
    const int64_t f = 1 + 4 * k;  // skip the T-pose; 120 -> 30 fps
    ASSERT_LT(f, a.size(0));
    const double direct = (a[f][0] - b[f][0]).norm().item<double>() * unit;
    const double converted = (in.joints[0][k][pelvis] - in.joints[1][k][pelvis]).norm().item<double>();
    EXPECT_NEAR(converted, direct, 2e-3) << "frame " << k;
  }
}

TEST(CmuPair, MismatchedOrMissingFilesAreRefused) {
  EXPECT_THROW(import_cmu_pair(a_path, test::data_path("cmu/missing.bvh")), IoError);
  const std::string other = ::testing::TempDir() + "/hitmm_short.bvh";
  {
    auto bvh = read_bvh(a_path);
    std::FILE* f = std::fopen(other.c_str(), "w");
    std::fputs("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n"
               " End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 3\nFrame Time: 0.0083333\n"
               "0 0 0\n0 0 0\n0 0 0\n", f);
    std::fclose(f);
  }
  EXPECT_THROW(import_cmu_pair(a_path, other), FormatError);
}

TEST(CmuPair, ResampleKeepsEndpointsAndInterpolates) {
  auto frames = at::arange(9, at::kFloat).unsqueeze(1);  // 9 frames at 120 fps
  auto out = resample_frames(frames, 120.0, 30.0);
  ASSERT_EQ(out.size(0), 3);
  EXPECT_FLOAT_EQ(out[1][0].item<float>(), 4.0f);
  auto half = resample_frames(at::arange(3, at::kFloat).unsqueeze(1), 1.0, 2.0);
  ASSERT_EQ(half.size(0), 5);
  EXPECT_FLOAT_EQ(half[1][0].item<float>(), 0.5f);
}

}  // namespace
}  // namespace hitmm
