#include <gtest/gtest.h>
#include <torch/torch.h>

#include <set>

#include "hitmm/core/errors.h"
#include "hitmm/tokenizer/residual_vq.h"

namespace hitmm {
namespace {

QuantizerConfig rvq_config(int64_t n_layers, int64_t n_codes, int64_t code_dim) {
  QuantizerConfig c;
  c.n_layers = n_layers;
  c.n_codes = n_codes;
  c.code_dim = code_dim;
  return c;
}

// Layer 0: multiples of 10 on a line; layer 1: offsets of -1, 0, 1.
ResidualVq crafted_rvq() {
  ResidualVq rvq(rvq_config(2, 3, 1));
  rvq->layer(0)->set_codebook(torch::tensor({0.0f, 10.0f, 20.0f}).reshape({3, 1}));
  rvq->layer(1)->set_codebook(torch::tensor({-1.0f, 0.0f, 1.0f}).reshape({3, 1}));
  return rvq;
}

TEST(ResidualVq, QuantizesResidualsLayerByLayer) {
  auto rvq = crafted_rvq();
  rvq->eval();
  auto x = torch::tensor({11.1f, 18.8f, 0.2f, 9.2f}).reshape({4, 1});
  auto expected = torch::tensor({1, 2, 2, 0, 0, 1, 1, 0}, torch::kLong).reshape({4, 2});
  EXPECT_TRUE(torch::equal(rvq->quantize(x), expected));
  auto gen = seeded_generator(1);
  auto out = rvq->forward(x, gen);
  EXPECT_EQ(out.n_active_layers, 2);
  EXPECT_TRUE(torch::equal(out.indices, expected));
  EXPECT_TRUE(
      torch::allclose(out.quantized, torch::tensor({11.0f, 19.0f, 0.0f, 9.0f}).reshape({4, 1})));
  EXPECT_TRUE(torch::allclose(rvq->dequantize(expected), out.quantized));
}

TEST(ResidualVq, StraightThroughGradientAndCommitment) {
  auto rvq = crafted_rvq();
  rvq->eval();
  auto x = torch::tensor({11.1f, 18.8f}).reshape({2, 1}).requires_grad_(true);
  auto gen = seeded_generator(1);
  auto out = rvq->forward(x, gen);
  (out.quantized.sum() + 0.0 * out.commitment).backward();
  EXPECT_TRUE(torch::allclose(x.grad(), torch::ones({2, 1})));
  // layer 0 residuals 1.1, -1.2 vs code 0 -> MSE 1.225; layer 1 residuals 0.1, -0.2 vs +-1 codes.
  double layer0 = (1.1 * 1.1 + 1.2 * 1.2) / 2, layer1 = (0.1 * 0.1 + 0.2 * 0.2) / 2;
  EXPECT_NEAR(out.commitment.item<float>(), (layer0 + layer1) / 2, 1e-5);
}

TEST(ResidualVq, DropoutAlwaysKeepsLayerZero) {
  auto config = rvq_config(4, 8, 3);
  config.quantize_dropout_prob = 1.0;
  ResidualVq rvq(config);
  rvq->train();
  auto gen = seeded_generator(7);
  std::set<int64_t> seen;
  for (int i = 0; i < 60; ++i) {
    auto out = rvq->forward(torch::randn({16, 3}, gen), gen);
    ASSERT_GE(out.n_active_layers, 1);
    ASSERT_LE(out.n_active_layers, 4);
    seen.insert(out.n_active_layers);
    EXPECT_TRUE(out.indices.select(1, 0).ge(0).all().item<bool>());
    for (int64_t q = 0; q < 4; ++q) {
      bool present = q < out.n_active_layers;
      EXPECT_EQ(out.indices.select(1, q).ge(0).all().item<bool>(), present) << "layer " << q;
    }
  }
  EXPECT_EQ(seen.size(), 4u) << "every k in [0, Q-1] should occur";

  config.quantize_dropout_prob = 0.0;
  ResidualVq full(config);
  full->train();
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(full->forward(torch::randn({16, 3}, gen), gen).n_active_layers, 4);
  rvq->eval();
  EXPECT_EQ(rvq->forward(torch::randn({16, 3}, gen), gen).n_active_layers, 4)
      << "no dropout in eval";
}

TEST(ResidualVq, AbsentLayersDequantizeAsZero) {
  auto rvq = crafted_rvq();
  auto both = torch::tensor({1, 2, 2, 0}, torch::kLong).reshape({2, 2});
  auto base_only = torch::tensor({1, -1, 2, -1}, torch::kLong).reshape({2, 2});
  auto first_layer = torch::tensor({1, 2}, torch::kLong).reshape({2, 1});
  EXPECT_TRUE(
      torch::allclose(rvq->dequantize(base_only), torch::tensor({10.0f, 20.0f}).reshape({2, 1})));
  EXPECT_TRUE(torch::equal(rvq->dequantize(base_only), rvq->dequantize(first_layer)));
  EXPECT_TRUE(
      torch::allclose(rvq->dequantize(both), torch::tensor({11.0f, 19.0f}).reshape({2, 1})));
  EXPECT_THROW(rvq->dequantize(torch::tensor({3, 0}, torch::kLong).reshape({1, 2})),
               InvalidArgument);
  EXPECT_THROW(rvq->dequantize(torch::tensor({-2, 0}, torch::kLong).reshape({1, 2})),
               InvalidArgument);
  EXPECT_THROW(rvq->dequantize(torch::zeros({1, 3}, torch::kLong)), InvalidArgument);
}

TEST(ResidualVq, UsageAndPerplexityIgnoreAbsentTokens) {
  // layer 0: codes 0, 0, 1, 1 -> perplexity 2; layer 1: code 2 once, rest absent -> 1.
  auto tokens = torch::tensor({0, 2, 0, -1, 1, -1, 1, -1}, torch::kLong).reshape({1, 4, 2});
  auto usage = code_usage(tokens, 3);
  EXPECT_TRUE(torch::equal(usage, torch::tensor({2, 2, 0, 0, 0, 1}, torch::kLong).reshape({2, 3})));
  auto perplexity = code_perplexity(tokens, 3);
  EXPECT_NEAR(perplexity[0].item<double>(), 2.0, 1e-9);
  EXPECT_NEAR(perplexity[1].item<double>(), 1.0, 1e-9);
  auto none = torch::full({2, 1}, -1, torch::kLong);
  EXPECT_EQ(code_perplexity(none, 3)[0].item<double>(), 0.0);
}

}  // namespace
}  // namespace hitmm
