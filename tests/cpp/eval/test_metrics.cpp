// The metrics of the evaluation protocol on crafted embeddings with known answers.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <random>

#include "hitmm/eval/metrics.h"
#include "hitmm/core/errors.h"
#include "../test_errors.h"

namespace hitmm {
namespace {

TEST(RPrecision, RanksOfTheOwnMotionAmongTheBatch) {
  auto text = torch::eye(8) * 6;  // [8, 8] distinct embeddings
  std::mt19937_64 rng(1);
  auto top = r_precision(text, text.clone(), 8, rng);
  EXPECT_DOUBLE_EQ(top[0], 1.0);
  EXPECT_DOUBLE_EQ(top[2], 1.0);
  // On a line: texts at 0 1 2 3, their own motions at 3 2 1 0. Text 0 sees distances 3 2 1 0 (own
  // 4th), text 1: 2 1 0 1 (own 1, one nearer: 2nd), text 2: 1 0 1 2 (own 1: 2nd), text 3: own 4th.
  auto t = torch::arange(4, torch::kFloat).unsqueeze(1);          // [4, 1]: 0 1 2 3
  auto m = torch::tensor({3.0f, 2.0f, 1.0f, 0.0f}).unsqueeze(1);  // [4, 1]: 3 2 1 0
  std::mt19937_64 rng2(5);
  auto ranks = r_precision(t, m, 4, rng2);
  EXPECT_DOUBLE_EQ(ranks[0], 0.0);
  EXPECT_DOUBLE_EQ(ranks[1], 0.5);
  EXPECT_DOUBLE_EQ(ranks[2], 0.5);
}

TEST(RPrecision, SameSeedSameAnswerAndRemainderDropped) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(3);
  auto text = torch::randn({70, 5}, gen), motion = text + 0.8 * torch::randn({70, 5}, gen);
  std::mt19937_64 a(9), b(9);
  EXPECT_EQ(r_precision(text, motion, 32, a), r_precision(text, motion, 32, b));
  test::expect_error<InvalidArgument>([&] { std::mt19937_64 r(1); r_precision(text, motion, 2, r); },
                                      {"batch_size", ">= 3"});
  test::expect_error<InvalidArgument>([&] { std::mt19937_64 r(1); r_precision(text.slice(0, 0, 10), motion.slice(0, 0, 10), 32, r); },
                                      {"at least 32"});
}

TEST(MmDist, MeanDistanceOfPairs) {
  auto text = torch::zeros({2, 2});
  auto motion = torch::tensor({{3.0f, 4.0f}, {0.0f, 1.0f}});
  EXPECT_NEAR(mm_dist(text, motion), 3.0, 1e-12);
}

TEST(Fid, ZeroForTheSameSetAndAnalyticForAnAffineCopy) {
  auto gen = at::make_generator<at::CPUGeneratorImpl>(4);
  auto x = torch::randn({500, 4}, gen).to(torch::kDouble) * torch::tensor({1.0, 2.0, 0.5, 1.5}, torch::kDouble);
  EXPECT_NEAR(fid(x, x), 0.0, 1e-8);
  // y = 2x + 1: mu_y = 2 mu_x + 1, S_y = 4 S_x, so FID = |mu_x + 1|^2 + tr(S_x).
  auto y = 2 * x + 1;
  auto mu = x.mean(0);
  auto c = x - mu;
  const double trace = (c.t().matmul(c) / 499.0).trace().item<double>();
  const double expected = (mu + 1).pow(2).sum().item<double>() + trace;
  EXPECT_NEAR(fid(x, y), expected, 1e-6 * expected);
}

TEST(Diversity, MeanDistanceOfRandomPairs) {
  auto two = torch::tensor({{0.0f, 0.0f}, {3.0f, 4.0f}});
  std::mt19937_64 rng(2);
  EXPECT_NEAR(diversity(two, 300, rng), 5.0, 1e-9);  // every pair is the one pair
  auto groups = torch::stack({torch::tensor({{0.0f, 0.0f}, {1.0f, 0.0f}}), torch::tensor({{0.0f, 0.0f}, {0.0f, 3.0f}})});
  EXPECT_NEAR(mmodality(groups, 10, rng), 2.0, 1e-9);
  test::expect_error<InvalidArgument>([&] { diversity(two, 0, rng); }, {"pairs", ">= 1"});
  test::expect_error<InvalidArgument>([&] { mmodality(torch::zeros({3, 1, 2}), 10, rng); }, {"at least 2 generations"});
}

TEST(MeanCi, NinetyFivePercentIntervalOfTheMean) {
  auto v = mean_ci({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(v.mean, 2.5);
  EXPECT_NEAR(v.ci95, 1.96 * std::sqrt(1.25) / 2.0, 1e-12);
  EXPECT_EQ(format_mean_ci({0.5, 0.0125}), "0.500±0.013");
  EXPECT_DOUBLE_EQ(mean_ci({7.0}).ci95, 0.0);
}

}  // namespace
}  // namespace hitmm
