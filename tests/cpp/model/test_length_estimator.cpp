#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/model/length_estimator.h"
#include "hitmm/core/errors.h"
#include "hitmm/tokenizer/quantizer.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

LengthEstimatorConfig tiny_config() {
  LengthEstimatorConfig c;
  c.cond_dim = 8;
  c.hidden = 32;
  c.dropout = 0.0;
  return c;
}

TEST(LengthEstimator, BinsAndConfig) {
  auto def = LengthEstimatorConfig::default_config();
  EXPECT_EQ(def.n_bins(), 73);  // 3..75 tokens = 12..300 frames at x4
  EXPECT_EQ(LengthEstimatorConfig::from_json(def.to_json(), "len.json").to_json(), def.to_json());
  EXPECT_THROW(LengthEstimatorConfig::from_json(R"({"bins": 3})", "len.json"), FormatError);
  test::expect_error<FormatError>([] { LengthEstimatorConfig::from_json(R"({"min_tokens": 80})", "len.json"); }, {"len.json", "max_tokens"});
  LengthEstimator est(tiny_config());
  EXPECT_TRUE(torch::equal(est->length_to_bin(longs({1, 3, 10, 75, 90})), longs({0, 0, 7, 72, 72})));
  EXPECT_TRUE(torch::equal(est->bin_to_length(longs({0, 72})), longs({3, 75})));
  test::expect_error<InvalidArgument>([&] { est->forward(torch::zeros({2, 7})); }, {"cond"});
  test::expect_error<InvalidArgument>([&] { est->loss(torch::zeros({2, 8}), longs({4})); }, {"lengths"});
}

// Two conditions mapped to 10 and 60 tokens: after 100 Adam steps the loss is below 0.05, argmax
// recovers both lengths and sampling at a low temperature does too.
TEST(LengthEstimator, TinyModelLearnsAToyMapping) {
  torch::manual_seed(12);
  LengthEstimator est(tiny_config());
  torch::optim::Adam opt(est->parameters(), torch::optim::AdamOptions(1e-2));
  auto conds = torch::randn({2, 8});
  auto lengths = longs({10, 60});
  for (int step = 0; step < 100; ++step) {
    auto loss = est->loss(conds, lengths);
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
  est->eval();
  EXPECT_LT(est->loss(conds, lengths).item<double>(), 0.05);
  EXPECT_TRUE(torch::equal(est->argmax_lengths(conds), lengths));
  auto gen = seeded_generator(3);
  EXPECT_TRUE(torch::equal(est->sample_lengths(conds, gen, 0.1), lengths));
  auto g1 = seeded_generator(4), g2 = seeded_generator(4);
  EXPECT_TRUE(torch::equal(est->sample_lengths(conds, g1, 5.0), est->sample_lengths(conds, g2, 5.0)));
  test::expect_error<InvalidArgument>([&] { est->sample_lengths(conds, gen, 0.0); }, {"temperature"});
}

}  // namespace
}  // namespace hitmm
