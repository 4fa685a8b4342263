// Physical metrics on crafted two-person motions with known answers.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/eval/physical_metrics.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/kinematics.h"
#include "hitmm/motion/rotations.h"
#include "hitmm/motion/skeleton.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

// One person standing in the rest pose, feet on the floor, at (x, z): [22, 3].
at::Tensor standing(double x, double z) {
  auto local = quat_identity({1, n_joints});
  auto pose = forward_kinematics(local, torch::zeros({1, 3}), default_offsets())[0];  // [22, 3]
  pose = pose - torch::tensor({0.0f, pose.select(1, 1).min().item<float>(), 0.0f});
  return pose + torch::tensor({static_cast<float>(x), 0.0f, static_cast<float>(z)});
}

// Both persons still for T frames, 2 m apart: [2, T, 22, 3].
at::Tensor still_pair(int64_t T) {
  return torch::stack({standing(-1, 0).expand({T, 22, 3}), standing(1, 0).expand({T, 22, 3})}).contiguous();
}

TEST(PhysicalMetrics, StillPairApartIsClean) {
  auto m = measure_physics(still_pair(40));
  EXPECT_NEAR(m.foot_slide_cm, 0.0, 1e-6);
  EXPECT_NEAR(m.penetration_cm, 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(m.interpenetration, 0.0);
  EXPECT_NEAR(m.jitter, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(m.swapped, 0.0);
}

TEST(PhysicalMetrics, SinkingBelowTheFloorIsPenetration) {
  auto j = still_pair(40);
  j[0].select(2, 1).sub_(0.05);  // person 1 5 cm below the floor
  EXPECT_NEAR(measure_physics(j).penetration_cm, 2.5, 1e-3);  // mean over both persons
}

TEST(PhysicalMetrics, FeetSlidingOnTheFloorAreMeasured) {
  auto j = still_pair(40);
  auto step = torch::arange(40, torch::kFloat).view({1, 40, 1}) * 0.01;  // 1 cm per frame along x
  j.select(3, 0).add_(step.expand({2, 40, 22}));
  EXPECT_NEAR(measure_physics(j).foot_slide_cm, 1.0, 1e-3);
}

TEST(PhysicalMetrics, AlternatingNoiseIsJitter) {
  auto j = still_pair(40);
  auto sign = torch::arange(40, torch::kFloat).remainder(2) * 2 - 1;  // -1, 1, -1, ...
  j.select(3, 0).add_((sign * 0.001).view({1, 40, 1}).expand({2, 40, 22}));
  // Third difference of +-a is 8a per window: 8 mm * 30^3 = 216 m/s^3.
  EXPECT_NEAR(measure_physics(j, 30.0).jitter, 216.0, 1e-2);
}

TEST(PhysicalMetrics, WalkingThroughEachOtherSwapsAndInterpenetrates) {
  const int64_t T = 61;
  auto j = still_pair(T);
  auto s = torch::linspace(0, 2, T).view({T, 1});  // each walks 2 m towards and past the other
  j[0].select(2, 0).add_(s.expand({T, 22}));
  j[1].select(2, 0).sub_(s.expand({T, 22}));
  auto m = measure_physics(j);
  EXPECT_DOUBLE_EQ(m.swapped, 1.0);
  EXPECT_GT(m.interpenetration, 0.0);
  EXPECT_LT(m.interpenetration, 0.2);
  auto mean = mean_physics({m, measure_physics(still_pair(T))});
  EXPECT_DOUBLE_EQ(mean.swapped, 0.5);
}

TEST(PhysicalMetrics, BadInputIsRefused) {
  test::expect_error<InvalidArgument>([] { measure_physics(torch::zeros({2, 3, 22, 3})); }, {"at least 4 frames"});
  test::expect_error<InvalidArgument>([] { measure_physics(torch::zeros({1, 10, 22, 3})); }, {"joints"});
  auto j = still_pair(10);
  j[0][3][0][0] = NAN;
  EXPECT_THROW(measure_physics(j), InvalidArgument);
  EXPECT_THROW(mean_physics({}), InvalidArgument);
}

}  // namespace
}  // namespace hitmm
