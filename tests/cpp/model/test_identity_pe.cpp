#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "hitmm/model/crossover.h"
#include "hitmm/model/identity_pe.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

TEST(IdentityPe, EvenZeroBasedPositionsAreActiveWithoutSwap) {
  auto roles = role_ids(1, 6, torch::Tensor());
  EXPECT_TRUE(torch::equal(roles, longs({0, 1, 0, 1, 0, 1}).view({1, 6})));
  IdentityPe pe(8, 16);
  auto out = pe->forward(torch::zeros({1, 6, 8}));
  auto table = pe->pe.narrow(0, 0, 6);
  EXPECT_TRUE(torch::allclose(out[0][0] - table[0], pe->p_active, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(out[0][1] - table[1], pe->p_passive, 1e-5, 1e-6));
}

TEST(IdentityPe, RoleEmbeddingFollowsThePersonWhenSwapped) {
  // Tag each person's tokens (A = 0, B = 1), merge with a swap, and check every position's role.
  auto lengths = longs({3, 3});
  auto swap = torch::tensor({false, true});
  auto a = torch::zeros({2, 3}, torch::kLong), b = torch::ones({2, 3}, torch::kLong);
  auto person = crossover_merge(a, b, lengths, -1, swap);  // [2, 6]
  EXPECT_TRUE(torch::equal(person[1], longs({1, 0, 1, 0, 1, 0})));
  auto roles = role_ids(2, 6, swap);
  EXPECT_TRUE(torch::equal(roles, person)) << "active (0) must be person A in both samples";

  IdentityPe pe(8, 16);
  auto out = pe->forward(torch::zeros({2, 6, 8}), swap);
  auto table = pe->pe.narrow(0, 0, 6);
  EXPECT_TRUE(torch::allclose(out[1][1] - table[1], pe->p_active, 1e-5, 1e-6));   // A's first token
  EXPECT_TRUE(torch::allclose(out[1][0] - table[0], pe->p_passive, 1e-5, 1e-6));  // B's first token
}

TEST(IdentityPe, SinusoidalTableAndLengthLimit) {
  auto t = sinusoidal_table(10, 4);
  EXPECT_NEAR(t[3][0].item<float>(), std::sin(3.0), 1e-6);
  EXPECT_NEAR(t[3][1].item<float>(), std::cos(3.0), 1e-6);
  EXPECT_NEAR(t[3][2].item<float>(), std::sin(3.0 / 100.0), 1e-6);
  IdentityPe pe(4, 6);
  test::expect_error<InvalidArgument>([&] { pe->forward(torch::zeros({1, 8, 4})); }, {"max_tokens = 6"});
  test::expect_error<InvalidArgument>([&] { pe->forward(torch::zeros({1, 4, 5})); }, {"identity PE input"});
  test::expect_error<InvalidArgument>([&] { pe->forward(torch::zeros({1, 4, 4}), torch::tensor({true, false})); }, {"swap"});
}

}  // namespace
}  // namespace hitmm
