#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/tokenizer/quantizer.h"

namespace hitmm {
namespace {

QuantizerConfig small_config(int64_t n_codes, int64_t code_dim) {
  QuantizerConfig c;
  c.n_codes = n_codes;
  c.code_dim = code_dim;
  return c;
}

// Four well-separated 2-D codes.
torch::Tensor four_codes() {
  return torch::tensor({0.0f, 0.0f, 10.0f, 10.0f, -10.0f, -10.0f, 100.0f, 100.0f}).reshape({4, 2});
}

TEST(Quantizer, KnownCodebookQuantizesCraftedInputsExactly) {
  Quantizer q(small_config(4, 2));
  q->set_codebook(four_codes());
  q->eval();
  auto x = torch::tensor({9.0f, 11.0f, 0.4f, -0.3f, 99.0f, 101.0f, -8.0f, -12.0f, 4.9f, 4.9f})
               .reshape({5, 2});
  auto expected = torch::tensor({1, 0, 3, 2, 0}, torch::kLong);
  EXPECT_TRUE(torch::equal(q->nearest(x), expected));
  auto gen = seeded_generator(1);
  auto before = q->code_count.clone();
  auto step = q->forward(x, gen);
  EXPECT_TRUE(torch::equal(step.indices, expected));
  EXPECT_TRUE(torch::equal(step.codes, four_codes().index_select(0, expected)));
  EXPECT_TRUE(torch::equal(q->code_count, before)) << "eval must not update the codebook";
  EXPECT_TRUE(torch::equal(q->codebook, four_codes()));
  auto looked_up = q->lookup(torch::tensor({3, -1, 1}, torch::kLong));
  EXPECT_TRUE(torch::equal(looked_up[0], four_codes()[3]));
  EXPECT_TRUE(torch::equal(looked_up[1], torch::zeros({2})));
  EXPECT_TRUE(torch::equal(looked_up[2], four_codes()[1]));
}

TEST(Quantizer, EmaMovesCodesTowardTheirAssignments) {
  Quantizer q(small_config(2, 2));
  q->set_codebook(torch::tensor({0.0f, 0.0f, 10.0f, 10.0f}).reshape({2, 2}));
  q->train();
  // Four rows around (1, 1) go to code 0, four around (11, 11) to code 1.
  auto x = torch::tensor({1.0f, 1.0f, 1.5f, 0.5f, 0.5f, 1.5f, 1.0f, 1.0f, 11.0f, 11.0f, 11.5f,
                          10.5f, 10.5f, 11.5f, 11.0f, 11.0f})
               .reshape({8, 2});
  auto gen = seeded_generator(2);
  auto step = q->forward(x, gen);
  EXPECT_TRUE(torch::equal(step.indices, torch::tensor({0, 0, 0, 0, 1, 1, 1, 1}, torch::kLong)));
  // count = 0.99 * 1 + 0.01 * 4; sum = 0.99 * code + 0.01 * (sum of the 4 rows)
  EXPECT_NEAR(q->code_count[0].item<float>(), 1.03f, 1e-6);
  EXPECT_NEAR(q->codebook[0][0].item<float>(), 0.04f / 1.03f, 1e-6);
  EXPECT_NEAR(q->codebook[1][0].item<float>(), (9.9f + 0.44f) / 1.03f, 1e-5);
  for (int i = 0; i < 500; ++i) q->forward(x, gen);
  EXPECT_NEAR(q->codebook[0][0].item<float>(), 1.0f, 0.02f);
  EXPECT_NEAR(q->codebook[1][1].item<float>(), 11.0f, 0.02f);
  EXPECT_NEAR(q->code_count[0].item<float>(), 4.0f, 0.05f);
}

TEST(Quantizer, DeadCodeIsResetToACurrentInput) {
  Quantizer q(small_config(4, 2));
  q->set_codebook(four_codes());
  q->train();
  auto x = torch::tensor({1.0f, 1.0f, 2.0f, 2.0f, 9.0f, 9.0f, 12.0f, 12.0f}).reshape({4, 2});
  auto gen = seeded_generator(3);
  q->forward(x, gen);
  // Codes 2 and 3 got nothing: their EMA count fell to 0.99 < 1, so each now holds an input row.
  for (int code : {2, 3}) {
    auto row = q->codebook[code];
    EXPECT_TRUE(torch::any(torch::all(x.eq(row.unsqueeze(0)), 1)).item<bool>())
        << "code " << code << " = " << row;
    EXPECT_FLOAT_EQ(q->code_count[code].item<float>(), 1.0f);
    EXPECT_TRUE(torch::equal(q->code_sum[code], row));
  }
  EXPECT_GT(q->code_count[0].item<float>(), 1.0f);  // live codes keep their statistics
}

TEST(Quantizer, FirstTrainingBatchInitialisesTheCodebookFromItsRows) {
  Quantizer q(small_config(8, 3));
  EXPECT_FALSE(q->is_initialized());
  q->train();
  auto x = torch::randn({20, 3}, torch::TensorOptions().dtype(torch::kFloat));
  auto gen = seeded_generator(4);
  auto step = q->forward(x, gen);
  EXPECT_TRUE(q->is_initialized());
  // The codes chosen for the first batch are rows of that batch.
  for (int64_t i = 0; i < step.codes.size(0); ++i) {
    EXPECT_TRUE(torch::any(torch::all(x.eq(step.codes[i].unsqueeze(0)), 1)).item<bool>());
  }
  EXPECT_NEAR(step.commitment.item<float>(), torch::mse_loss(x, step.codes).item<float>(), 1e-7);
}

TEST(Quantizer, StateIsInRegisteredBuffersAndTrainingIsReproducible) {
  auto run = [](bool gumbel) {
    auto config = small_config(16, 4);
    config.gumbel_sampling = gumbel;
    Quantizer q(config);
    q->train();
    auto gen = seeded_generator(5);
    auto data_gen = seeded_generator(6);
    for (int i = 0; i < 5; ++i) q->forward(torch::randn({12, 4}, data_gen), gen);
    return q;
  };
  for (bool gumbel : {false, true}) {
    auto a = run(gumbel), b = run(gumbel);
    auto buffers = a->named_buffers();
    ASSERT_EQ(buffers.size(), 4u);
    for (const char* name : {"codebook", "code_sum", "code_count", "initialized"}) {
      ASSERT_TRUE(buffers.contains(name)) << name;
      EXPECT_TRUE(torch::equal(buffers[name], b->named_buffers()[name])) << name;
    }
    EXPECT_TRUE(buffers["codebook"].is_same(a->codebook)) << "updates must stay in place";
    EXPECT_TRUE(a->parameters().empty());
  }
}

}  // namespace
}  // namespace hitmm
