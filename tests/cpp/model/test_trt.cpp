#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/model/cfg.h"
#include "hitmm/model/crossover.h"
#include "hitmm/model/masking.h"
#include "hitmm/model/trt.h"
#include "hitmm/tokenizer/quantizer.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

TrtConfig tiny_config() {
  TrtConfig c;
  c.name = "tiny";
  c.latent = 32;
  c.layers = 1;
  c.heads = 2;
  c.ff = 64;
  c.dropout = 0.0;
  c.n_codes = 8;
  c.n_quantizers = 3;
  c.cond_dim = 8;
  c.max_tokens = 16;
  return c;
}

TEST(Trt, HeadIsTiedToTheTokenEmbeddingOfLayerQ) {
  torch::manual_seed(2);
  Trt trt(tiny_config());
  trt->eval();
  auto params = trt->named_parameters();
  for (const char* key : {"token_emb", "layer_emb.weight", "pe.p_active", "null_cond", "blocks.0.attn.q_proj.weight",
                          "head_proj.weight", "head_bias"}) {
    EXPECT_NE(params.find(key), nullptr) << key;
  }
  EXPECT_EQ(params.find("head.weight"), nullptr);
  torch::NoGradGuard no_grad;
  auto tokens = torch::randint(0, 8, {1, 4, 3}, torch::kLong);
  auto cond = torch::randn({1, 8});
  auto before = trt->forward(tokens, longs({1}), longs({2}), cond);
  EXPECT_EQ(before.sizes(), (std::vector<int64_t>{1, 4, 8}));
  // Layer 2 is not an input for q = 1 and layer 1 is not used by any input: changing the
  // embedding of code 5 in layer 1 changes only the logit of code 5.
  trt->token_emb[1][5].add_(1.0);
  auto after = trt->forward(tokens, longs({1}), longs({2}), cond);
  auto diff = (after - before).abs().sum(at::IntArrayRef{0, 1});  // [n_codes]
  EXPECT_GT(diff[5].item<float>(), 1e-4);
  EXPECT_LT((diff.sum() - diff[5]).item<float>(), 1e-6);
}

TEST(Trt, AbsentAndLaterLayersContributeNothing) {
  torch::manual_seed(3);
  Trt trt(tiny_config());
  trt->eval();
  torch::NoGradGuard no_grad;
  auto cond = torch::randn({1, 8});
  auto tokens = torch::randint(0, 8, {1, 4, 3}, torch::kLong);
  auto q1 = trt->forward(tokens, longs({1}), longs({2}), cond);
  auto only_base = tokens.clone();
  only_base.narrow(2, 1, 2).fill_(-1);
  EXPECT_TRUE(torch::allclose(trt->forward(only_base, longs({1}), longs({2}), cond), q1, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(trt->forward(tokens.narrow(2, 0, 1), longs({1}), longs({2}), cond), q1, 1e-5, 1e-6));
  EXPECT_FALSE(torch::allclose(trt->forward(tokens, longs({2}), longs({2}), cond), q1, 1e-5, 1e-6));
}

TEST(Trt, PaddingInvarianceAndTargets) {
  torch::manual_seed(4);
  Trt trt(tiny_config());
  trt->eval();
  torch::NoGradGuard no_grad;
  auto cond = torch::randn({2, 8});
  auto tokens = torch::randint(0, 8, {2, 10, 3}, torch::kLong);
  auto alone = trt->forward(tokens.narrow(0, 0, 1).narrow(1, 0, 4), longs({2}), longs({2}), cond.narrow(0, 0, 1));
  auto batched = trt->forward(tokens, longs({2, 1}), longs({2, 5}), cond);
  EXPECT_TRUE(torch::allclose(batched[0].narrow(0, 0, 4), alone[0], 1e-5, 1e-5));
  auto targets = residual_targets(tokens, longs({2, 1}), longs({2, 5}));
  EXPECT_TRUE(torch::equal(targets[0].narrow(0, 0, 4), tokens[0].narrow(0, 0, 4).select(1, 2)));
  EXPECT_TRUE(targets[0].narrow(0, 4, 6).eq(-1).all().item<bool>());
  EXPECT_TRUE(torch::equal(targets[1], tokens[1].select(1, 1)));
  auto gen = seeded_generator(1);
  auto layers = trt->sample_layers(4000, gen);
  EXPECT_EQ(layers.min().item<int64_t>(), 1);
  EXPECT_EQ(layers.max().item<int64_t>(), 2);
  auto config = tiny_config();
  config.filled_layers = 1;
  EXPECT_TRUE(Trt(config)->sample_layers(400, gen).eq(1).all().item<bool>());  // only the layers it fills
}

TEST(Trt, BadArgumentsAreInvalidArgumentNamingThem) {
  Trt trt(tiny_config());
  auto tokens = torch::zeros({1, 4, 3}, torch::kLong);
  auto cond = torch::zeros({1, 8});
  test::expect_error<InvalidArgument>([&] { trt->forward(tokens, longs({0}), longs({2}), cond); }, {"layer must lie in [1, 2]"});
  test::expect_error<InvalidArgument>([&] { trt->forward(tokens, longs({3}), longs({2}), cond); }, {"layer"});
  test::expect_error<InvalidArgument>([&] { trt->forward(torch::zeros({1, 4, 4}, torch::kLong), longs({1}), longs({2}), cond); }, {"tokens"});
  test::expect_error<InvalidArgument>([&] { trt->forward(tokens - 2, longs({1}), longs({2}), cond); }, {"tokens must lie in [-1, 7]"});
  test::expect_error<InvalidArgument>([&] { trt->forward(tokens, longs({1}), longs({3}), cond); }, {"lengths"});
  test::expect_error<InvalidArgument>([&] { trt->forward(tokens, longs({1}), longs({2}), torch::zeros({2, 8})); }, {"cond"});
}

// Two conditions, each with a fixed 3-layer pattern of 2n = 8 interleaved tokens. After 150 Adam
// steps (q sampled per sample, 20% condition dropout) the model predicts both residual layers of
// both patterns exactly with loss < 0.1.
TEST(Trt, TinyModelLearnsAToyMapping) {
  torch::manual_seed(9);
  auto config = tiny_config();
  Trt trt(config);
  torch::optim::Adam opt(trt->parameters(), torch::optim::AdamOptions(3e-3));
  auto conds = torch::randn({2, 8});
  auto gen0 = seeded_generator(10);
  auto patterns = at::randint(8, {2, 8, 3}, gen0, torch::TensorOptions().dtype(torch::kLong));
  auto gen = seeded_generator(11);
  const int64_t batch = 16;
  auto lengths = torch::full({batch}, 4, torch::kLong);
  for (int step = 0; step < 150; ++step) {
    auto which = at::randint(2, {batch}, gen, torch::TensorOptions().dtype(torch::kLong));
    auto tokens = patterns.index_select(0, which);
    auto layer = trt->sample_layers(batch, gen);
    auto logits = trt->forward(tokens, layer, lengths, conds.index_select(0, which),
                               sample_cond_drop(batch, config.cond_drop_prob, gen));
    auto loss = masked_cross_entropy(logits, residual_targets(tokens, layer, lengths),
                                     interleaved_real_mask(lengths, 8));
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
  trt->eval();
  torch::NoGradGuard no_grad;
  for (int64_t q = 1; q < 3; ++q) {
    auto layer = torch::full({2}, q, torch::kLong);
    auto logits = trt->forward(patterns, layer, longs({4, 4}), conds);
    auto targets = residual_targets(patterns, layer, longs({4, 4}));
    EXPECT_LT(masked_cross_entropy(logits, targets, torch::ones({2, 8}, torch::kBool)).item<double>(), 0.1) << q;
    EXPECT_TRUE(torch::equal(logits.argmax(-1), targets)) << "layer " << q;
  }
}

}  // namespace
}  // namespace hitmm
