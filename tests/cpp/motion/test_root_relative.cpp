// The root-relative feature form: exact round trip, translation invariance, shapes.
#include <gtest/gtest.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/root_relative.h"
#include "../test_support.h"

namespace hitmm {
namespace {

at::Tensor walking_features(uint64_t seed, double start_x) {
  auto positions = test::smooth_motion(50, seed, 1.0, 0.7, start_x);  // walks ~1 m
  return encode_features(positions, rotations_from_positions(positions, default_offsets()));
}

TEST(RootRelative, RoundTripRestoresAbsolutePositions) {
  auto f = at::stack({walking_features(3, 0.4), walking_features(4, -1.3)});  // [2, 49, 262]
  auto local = to_root_relative(f);
  auto back = from_root_relative(local, root_start(f));
  EXPECT_LT((back - f).abs().max().item<double>(), 1e-4);
  // The pelvis X/Z channels are zero and heights are untouched.
  EXPECT_EQ(local.select(-1, 0).abs().max().item<double>(), 0.0);
  EXPECT_EQ(local.select(-1, 2).abs().max().item<double>(), 0.0);
  EXPECT_TRUE(local.narrow(-1, 1, 1).equal(f.narrow(-1, 1, 1)));
}

TEST(RootRelative, TheFormDoesNotDependOnWhereTheBodyIs) {
  auto a = walking_features(5, 0.0);
  auto b = walking_features(5, 2.5);  // the same motion 2.5 m to the side
  EXPECT_GT((a - b).abs().max().item<double>(), 2.0);
  EXPECT_LT((to_root_relative(a) - to_root_relative(b)).abs().max().item<double>(), 1e-4);
  EXPECT_NEAR(root_start(b)[0].item<double>() - root_start(a)[0].item<double>(), 2.5, 1e-4);
}

// The anchored form keeps each pelvis's X/Z where it is and every other joint relative to it.
TEST(RootRelative, AnchoredFormKeepsWhereEachBodyStands) {
  auto f = at::stack({walking_features(3, 0.4), walking_features(4, -1.3)});  // [2, 49, 262]
  auto anchored = to_anchored(f);
  EXPECT_LT((from_anchored(anchored) - f).abs().max().item<double>(), 1e-5);
  EXPECT_LT((from_space(anchored, FeatureSpace::anchored, at::Tensor()) - f).abs().max().item<double>(), 1e-5);
  EXPECT_TRUE(anchored.select(-1, 0).equal(f.select(-1, 0)));  // pelvis X
  EXPECT_TRUE(anchored.select(-1, 2).equal(f.select(-1, 2)));  // pelvis Z
  // Every other joint is what the root-relative form has: the pose does not depend on the place.
  EXPECT_LT((pose_of(anchored, FeatureSpace::anchored) - to_root_relative(f)).abs().max().item<double>(), 1e-6);
  auto shifted = walking_features(3, 2.9);  // person 1's motion 2.5 m further
  EXPECT_NEAR((anchor_path(to_anchored(shifted)) - anchor_path(anchored[0])).select(-1, 0).mean().item<double>(), 2.5, 1e-4);
  EXPECT_EQ(parse_feature_space("anchored"), FeatureSpace::anchored);
  EXPECT_EQ(feature_space_name(FeatureSpace::root_relative), "root_relative");
  EXPECT_THROW(parse_feature_space("relative"), InvalidArgument);
}

TEST(RootRelative, BadShapesAreRefused) {
  EXPECT_THROW(to_root_relative(at::zeros({5, 261})), InvalidArgument);
  EXPECT_THROW(root_start(at::zeros({262})), InvalidArgument);
  EXPECT_THROW(from_root_relative(at::zeros({2, 5, 262}), at::zeros({3, 2})), InvalidArgument);
  EXPECT_EQ(to_space(walking_features(1, 0.0), FeatureSpace::absolute).size(1), n_feature_dims);
}

}  // namespace
}  // namespace hitmm
