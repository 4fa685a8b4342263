#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/model/cfg.h"
#include "hitmm/model/masking.h"
#include "hitmm/model/tmt.h"
#include "hitmm/core/errors.h"
#include "hitmm/tokenizer/quantizer.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

TmtConfig tiny_config() {
  TmtConfig c;
  c.name = "tiny";
  c.latent = 32;
  c.layers = 1;
  c.heads = 2;
  c.ff = 64;
  c.dropout = 0.0;
  c.n_codes = 16;
  c.cond_dim = 8;
  c.max_tokens = 16;
  return c;
}

TEST(TmtConfig, NamedConfigsValidateAndRoundTripThroughJson) {
  auto paper = TmtConfig::named("paper");
  EXPECT_EQ(paper.layers, 6);
  EXPECT_EQ(paper.heads, 6);
  EXPECT_EQ(paper.latent, 384);
  auto def = TmtConfig::named("default");
  EXPECT_EQ(def.layers, 2);
  EXPECT_EQ(def.latent, 128);
  paper.validate();
  def.validate();
  EXPECT_TRUE(TmtConfig::from_json(paper.to_json(), "paper.json") == paper);
  auto partial = TmtConfig::from_json(R"({"layers": 2, "dropout": 0.0})", "x.json");
  EXPECT_EQ(partial.layers, 2);
  EXPECT_EQ(partial.latent, 128);
  EXPECT_THROW(TmtConfig::from_json(R"({"layer": 2})", "x.json"), FormatError);
  EXPECT_THROW(TmtConfig::from_json(R"({"layers": "two"})", "x.json"), FormatError);
  test::expect_error<FormatError>([] { TmtConfig::from_json(R"({"heads": 5})", "x.json"); }, {"x.json", "heads"});
  test::expect_error<InvalidArgument>([] { TmtConfig::named("huge"); }, {"allowed: default, paper"});
  auto trt = TrtConfig::named("paper");
  EXPECT_EQ(trt.layers, 8);
  EXPECT_EQ(trt.heads, 8);
  EXPECT_EQ(trt.latent, 384);
  EXPECT_DOUBLE_EQ(trt.cond_drop_prob, 0.2);
  EXPECT_TRUE(TrtConfig::from_json(trt.to_json(), "trt.json") == trt);
  EXPECT_EQ(trt.top_layer(), 5);  // the paper's TRT fills every residual layer
  auto small = TrtConfig::named("default");
  EXPECT_EQ(small.filled_layers, 2);
  EXPECT_EQ(small.top_layer(), 2);
  EXPECT_TRUE(TrtConfig::from_json(small.to_json(), "trt.json") == small);
  // A config written before the field existed fills every layer, as it was trained to.
  EXPECT_EQ(TrtConfig::from_json(R"({"n_quantizers": 6})", "old.json").top_layer(), 5);
  EXPECT_EQ(TrtConfig::from_json(R"({"n_quantizers": 3, "filled_layers": 4})", "x.json").top_layer(), 2);
  test::expect_error<FormatError>([] { TrtConfig::from_json(R"({"filled_layers": -1})", "x.json"); }, {"x.json", "filled_layers"});
}

TEST(Tmt, WeightsAreNamedAsCheckpointKeys) {
  Tmt tmt(tiny_config());
  auto params = tmt->named_parameters();
  for (const char* key : {"token_emb.weight", "pe.p_active", "pe.p_passive", "null_cond", "cond_proj.weight",
                          "blocks.0.temporal.attn.q_proj.weight", "blocks.0.temporal.norm1.modulation.weight",
                          "blocks.0.interactive.cross_attn.k_proj.weight", "blocks.0.interactive.ffn.fc1.weight",
                          "final_norm.modulation.bias", "head.weight"}) {
    EXPECT_NE(params.find(key), nullptr) << key;
  }
  EXPECT_NE(tmt->named_buffers().find("pe.pe"), nullptr);
  EXPECT_EQ(tmt->token_emb->weight.size(0), 18);  // 16 codes + [MASK] + [PAD]
}

TEST(Tmt, DefaultConfigRunsAFullLengthBatch) {
  Tmt tmt(TmtConfig::default_config());
  tmt->eval();
  torch::NoGradGuard no_grad;
  auto tokens = torch::full({2, 150}, 512, torch::kLong);  // all [MASK]
  auto cond = torch::zeros({2, tmt->config().cond_dim});
  auto logits = tmt->guided_logits(tokens, longs({75, 40}), cond, 2.0, torch::tensor({false, true}));
  EXPECT_EQ(logits.sizes(), (std::vector<int64_t>{2, 150, 512}));
  EXPECT_TRUE(torch::isfinite(logits).all().item<bool>());
}

TEST(Tmt, PaddingInvariance) {
  torch::manual_seed(1);
  Tmt tmt(tiny_config());
  tmt->eval();
  torch::NoGradGuard no_grad;
  auto cond = torch::randn({2, 8});
  auto short_tokens = longs({1, 2, 16, 4}).view({1, 4});  // n_b = 2
  auto alone = tmt->forward(short_tokens, longs({2}), cond.narrow(0, 0, 1));
  auto batch_tokens = torch::full({2, 12}, 5, torch::kLong);
  batch_tokens[0].narrow(0, 0, 4).copy_(short_tokens[0]);
  batch_tokens[0].narrow(0, 4, 8).fill_(7);  // whatever sits in the pads is ignored
  auto batched = tmt->forward(batch_tokens, longs({2, 6}), cond);
  EXPECT_TRUE(torch::allclose(batched[0].narrow(0, 0, 4), alone[0], 1e-5, 1e-5));
}

TEST(Tmt, DeterministicUnderASeedWithDropout) {
  auto config = tiny_config();
  config.dropout = 0.3;
  auto run = [&] {
    torch::manual_seed(5);  // weight init
    Tmt tmt(config);
    tmt->train();
    tmt->set_dropout_seed(11);
    auto cond = torch::ones({1, 8});
    return tmt->forward(longs({1, 2, 3, 16}).view({1, 4}), longs({2}), cond, torch::Tensor(), torch::tensor({true}));
  };
  EXPECT_TRUE(torch::equal(run(), run()));
}

TEST(Tmt, BadArgumentsAreInvalidArgumentNamingThem) {
  Tmt tmt(tiny_config());
  auto tokens = torch::zeros({2, 4}, torch::kLong);
  auto cond = torch::zeros({2, 8});
  test::expect_error<InvalidArgument>([&] { tmt->forward(tokens, longs({2, 3}), cond); }, {"lengths"});
  test::expect_error<InvalidArgument>([&] { tmt->forward(tokens, longs({2, 2}), torch::zeros({2, 7})); }, {"cond"});
  test::expect_error<InvalidArgument>([&] { tmt->forward(tokens.view({8}), longs({2, 2}), cond); }, {"tokens"});
  test::expect_error<InvalidArgument>([&] { tmt->forward(torch::zeros({2, 18}, torch::kLong), longs({2, 2}), cond); }, {"max_tokens"});
  test::expect_error<InvalidArgument>([&] { tmt->forward(tokens + 17, longs({2, 2}), cond); }, {"tokens (real positions)"});
  test::expect_error<InvalidArgument>([&] { tmt->forward(tokens, longs({2, 2}), cond, torch::tensor({true})); }, {"drop_cond"});
  test::expect_error<InvalidArgument>([&] { tmt->forward(tokens, longs({2, 2}), cond, torch::Tensor(), torch::zeros({2})); }, {"swap"});
}

// Two conditions, each mapped to a fixed interleaved pattern of 2n = 8 codes. Trained with the
// real masking (cosine schedule, 80/10/10) and 10% condition dropout for 150 Adam steps, the model
// must recover each pattern from an all-[MASK] input: loss < 0.1 and every code right.
TEST(Tmt, TinyModelLearnsAToyMapping) {
  torch::manual_seed(7);
  auto config = tiny_config();
  Tmt tmt(config);
  torch::optim::Adam opt(tmt->parameters(), torch::optim::AdamOptions(3e-3));
  auto conds = torch::randn({2, 8});
  auto patterns = longs({1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 10, 10, 11, 11, 12, 12}).view({2, 8});
  auto gen = seeded_generator(8);
  const int64_t batch = 16;
  auto lengths = torch::full({batch}, 4, torch::kLong);
  for (int step = 0; step < 150; ++step) {
    auto which = at::randint(2, {batch}, gen, torch::TensorOptions().dtype(torch::kLong));
    auto tokens = patterns.index_select(0, which);
    auto masked = mask_for_training(tokens, lengths, config.n_codes, gen);
    auto logits = tmt->forward(masked.input, lengths, conds.index_select(0, which), sample_cond_drop(batch, 0.1, gen));
    auto loss = masked_cross_entropy(logits, tokens, masked.selected);
    opt.zero_grad();
    loss.backward();
    opt.step();
  }
  tmt->eval();
  torch::NoGradGuard no_grad;
  auto all_masked = torch::full({2, 8}, config.mask_id(), torch::kLong);
  auto logits = tmt->forward(all_masked, longs({4, 4}), conds);
  auto loss = masked_cross_entropy(logits, patterns, torch::ones({2, 8}, torch::kBool)).item<double>();
  EXPECT_LT(loss, 0.1);
  EXPECT_TRUE(torch::equal(logits.argmax(-1), patterns)) << logits.argmax(-1);
}

}  // namespace
}  // namespace hitmm
