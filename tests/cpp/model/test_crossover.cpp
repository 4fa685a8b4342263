#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/model/crossover.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

TEST(Crossover, MergeInterleavesWithPadsAtTheEnd) {
  auto a = torch::tensor({1, 2, 3, 11, 12, 99}, torch::kLong).view({2, 3});  // sample 1 has n_b = 2
  auto b = torch::tensor({4, 5, 6, 14, 15, 98}, torch::kLong).view({2, 3});
  auto merged = crossover_merge(a, b, longs({3, 2}), -1);
  auto expected = torch::tensor({1, 4, 2, 5, 3, 6, 11, 14, 12, 15, -1, -1}, torch::kLong).view({2, 6});
  EXPECT_TRUE(torch::equal(merged, expected)) << merged;
  auto mask = interleaved_real_mask(longs({3, 2}), 6);
  EXPECT_EQ(mask.sum().item<int64_t>(), 10);
  EXPECT_FALSE(mask[1][4].item<bool>());
}

TEST(Crossover, SplitInvertsMergeForLayeredTokensWithPadding) {
  torch::manual_seed(0);
  auto lengths = longs({5, 1, 3});
  auto a = torch::randint(0, 50, {3, 5, 4}, torch::kLong);
  auto b = torch::randint(0, 50, {3, 5, 4}, torch::kLong);
  auto swap = torch::tensor({false, true, true});
  auto merged = crossover_merge(a, b, lengths, -1, swap);
  ASSERT_EQ(merged.sizes(), (std::vector<int64_t>{3, 10, 4}));
  EXPECT_TRUE(torch::equal(merged.narrow(1, 2, 8)[1], torch::full({8, 4}, -1, torch::kLong)));
  auto [a2, b2] = crossover_split(merged, lengths, -1, swap);
  auto real = torch::arange(5).unsqueeze(0).lt(lengths.unsqueeze(1)).unsqueeze(2).expand({3, 5, 4});
  EXPECT_TRUE(torch::equal(a2.masked_select(real), a.masked_select(real)));
  EXPECT_TRUE(torch::equal(b2.masked_select(real), b.masked_select(real)));
  EXPECT_TRUE(a2.masked_select(real.logical_not()).eq(-1).all().item<bool>());
  EXPECT_TRUE(b2.masked_select(real.logical_not()).eq(-1).all().item<bool>());
}

TEST(Crossover, SwapPlacesTheSecondPersonFirst) {
  auto a = longs({1, 2}).view({1, 2});
  auto b = longs({7, 8}).view({1, 2});
  auto merged = crossover_merge(a, b, longs({2}), -1, torch::tensor({true}));
  EXPECT_TRUE(torch::equal(merged, longs({7, 1, 8, 2}).view({1, 4})));
}

TEST(Crossover, BadArgumentsAreInvalidArgumentNamingThem) {
  auto a = torch::zeros({2, 3}, torch::kLong);
  test::expect_error<InvalidArgument>([&] { crossover_merge(a, torch::zeros({2, 4}, torch::kLong), longs({1, 1})); }, {"b must have"});
  test::expect_error<InvalidArgument>([&] { crossover_merge(a, a, longs({1, 4})); }, {"lengths must lie in [1, 3]"});
  test::expect_error<InvalidArgument>([&] { crossover_merge(a, a, longs({1})); }, {"lengths"});
  test::expect_error<InvalidArgument>([&] { crossover_merge(a, a, longs({1, 1}), -1, torch::ones({2})); }, {"swap"});
  test::expect_error<InvalidArgument>([&] { crossover_split(torch::zeros({2, 5}), longs({1, 1})); }, {"merged"});
}

}  // namespace
}  // namespace hitmm
