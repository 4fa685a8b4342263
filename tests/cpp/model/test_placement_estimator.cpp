#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/core/errors.h"
#include "hitmm/model/placement_estimator.h"
#include "hitmm/motion/features.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

constexpr int64_t pelvis_vx = feature_block::velocities, pelvis_vz = feature_block::velocities + 2;

Normalizer identity() { return Normalizer(torch::zeros({n_feature_dims}), torch::ones({n_feature_dims})); }

PlacementConfig tiny_config(const std::string& inputs) {
  PlacementConfig c;
  c.cond_dim = 8;
  c.hidden = 32;
  c.dropout = 0.0;
  c.inputs = inputs;
  return c;
}

TEST(PlacementEstimator, ConfigReadsBothInputsAndOldFilesReadFrame0) {
  const auto path = tiny_config("path");
  EXPECT_EQ(PlacementConfig::from_json(path.to_json(), "p.json").to_json(), path.to_json());
  EXPECT_FALSE(PlacementConfig::from_json(R"({"cond_dim": 8})", "p.json").reads_path());
  test::expect_error<FormatError>([] { PlacementConfig::from_json(R"({"inputs": "last_frame"})", "p.json"); },
                                  {"p.json", "inputs", "first_frame, path"});
}

// The path holds each person's integrated pelvis velocity (the steps before each time) and reads
// only the first `frames` frames of a row: what lies after them (padding) changes nothing.
TEST(PlacementEstimator, PathIntegratesThePelvisAndStopsAtTheRowsFrames) {
  const int64_t F = 40;
  auto local = torch::zeros({2, 2, F, n_feature_dims});
  local.select(3, pelvis_vx).select(1, 1).fill_(0.05);  // person 2 steps 5 cm along +X per frame
  local.select(3, pelvis_vz).select(1, 0).fill_(-0.02);
  const auto frames = longs({F, 11});
  auto in = placement_input(identity(), local, frames);
  ASSERT_EQ(in.path.sizes(), (std::vector<int64_t>{2, 2, placement_path_samples, placement_path_dims}));
  const auto d_x = in.path.select(3, 66), d_z = in.path.select(3, 67);  // [B, 2, K]
  EXPECT_NEAR(d_x[0][1][0].item<double>(), 0.0, 1e-6);                              // frame 0: no step yet
  EXPECT_NEAR(d_x[0][1][placement_path_samples - 1].item<double>(), 0.05 * (F - 1), 1e-4);
  EXPECT_NEAR(d_z[0][0][placement_path_samples - 1].item<double>(), -0.02 * (F - 1), 1e-4);
  EXPECT_NEAR(d_x[1][1][placement_path_samples - 1].item<double>(), 0.05 * 10, 1e-4);  // the row's frame 10

  auto padded = local.clone();
  padded[1].narrow(1, 11, F - 11).normal_();
  EXPECT_TRUE(torch::equal(placement_input(identity(), padded, frames).path[1], in.path[1]));
  test::expect_error<InvalidArgument>([&] { placement_input(identity(), local, longs({F + 1, 3})); }, {"frames"});
  test::expect_error<InvalidArgument>([&] { placement_input(identity(), local, longs({0, 3})); }, {"frames"});
  test::expect_error<InvalidArgument>([&] { placement_input(identity(), local.select(1, 0), frames); }, {"[B, 2, F >= 1, 262]"});
}

// Person 2 stands still, then walks a distance that differs per row up to 0.6 m before person 1
// and stays there: the first frames are the same in every row, so only the path can say where person
// 2 started. The path estimator learns it; the frame-0 one cannot get below the rows' spread.
TEST(PlacementEstimator, OnlyThePathFindsWhereAPersonWhoWalksUpStarted) {
  torch::manual_seed(5);
  const int64_t B = 16, F = 48;
  auto distance = torch::linspace(0.5, 2.0, B);                  // [B] metres walked
  auto local = torch::zeros({B, 2, F, n_feature_dims});
  auto walking = local.select(3, pelvis_vx).select(1, 1).narrow(1, F / 4, F / 4);  // [B, F/4]
  walking.copy_((-distance / (F / 4)).unsqueeze(1).expand({B, F / 4}));
  auto offset = torch::stack({0.6 + distance, torch::zeros({B})}, 1);  // [B, 2]
  const auto in = placement_input(identity(), local, torch::full({B}, F, torch::kLong));
  ASSERT_TRUE(torch::equal(in.first[0], in.first[B - 1]));
  const auto cond = torch::randn({1, 8}).expand({B, 8}).contiguous();

  auto trained_loss = [&](const std::string& inputs) {
    torch::manual_seed(6);
    PlacementEstimator est(tiny_config(inputs));
    torch::optim::Adam opt(est->parameters(), torch::optim::AdamOptions(1e-2));
    for (int step = 0; step < 300; ++step) {
      auto loss = est->loss(cond, in, offset);
      opt.zero_grad();
      loss.backward();
      opt.step();
    }
    est->eval();
    return est->loss(cond, in, offset).item<double>();
  };
  EXPECT_LT(trained_loss("path"), 0.05);
  EXPECT_GT(trained_loss("first_frame"), 0.15);  // the spread: mean |distance - median| / 2 axes = 0.19
}

}  // namespace
}  // namespace hitmm
