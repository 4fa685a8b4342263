#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/core/errors.h"
#include "hitmm/tokenizer/rvq_vae.h"
#include "tokenizer_test_support.h"

namespace hitmm {
namespace {

using test::feature_batch;
using test::tiny_config;

// A tiny model whose codebooks hold data: one training step, all layers, on 128 token rows
// (more rows than codes, so that no layer's residual is exactly zero).
RvqVae trained_tiny(uint64_t seed = 11) {
  auto batch = feature_batch(8, 64, seed);
  torch::manual_seed(seed);
  RvqVae model(tiny_config());
  auto gen = seeded_generator(seed);
  model->train();
  torch::NoGradGuard no_grad;
  model->forward(batch.features, batch.normalizer.mean(), batch.normalizer.std(), gen, {},
                 model->n_layers());
  model->eval();
  return model;
}

TEST(Tokenizer, EncodeDecodeShapesForLengthsNotMultiplesOfFour) {
  auto batch = feature_batch(3, 23, 1);
  auto model = trained_tiny();
  auto lengths = torch::tensor({23, 9, 4}, torch::kLong);
  auto tokens = model->encode(batch.features, lengths);
  ASSERT_EQ(tokens.sizes(), (std::vector<int64_t>{3, 6, 3}));  // ceil(23 / 4) = 6
  EXPECT_EQ(tokens.scalar_type(), torch::kLong);
  // Token lengths 6, 3, 1; every layer holds -1 past them and a code before.
  const int64_t token_lengths[] = {6, 3, 1};
  for (int64_t b = 0; b < 3; ++b) {
    for (int64_t t = 0; t < 6; ++t) {
      bool real = t < token_lengths[b];
      auto column = tokens[b][t];
      EXPECT_EQ(column.ge(0).all().item<bool>(), real) << b << "," << t;
      EXPECT_EQ(column.eq(-1).all().item<bool>(), !real) << b << "," << t;
    }
  }
  auto decoded = model->decode(tokens);
  EXPECT_EQ(decoded.sizes(), (std::vector<int64_t>{3, 24, 262}));
  EXPECT_TRUE(torch::isfinite(decoded).all().item<bool>());
  EXPECT_EQ(model->encode(batch.features).sizes(), (std::vector<int64_t>{3, 6, 3}));
}

TEST(Tokenizer, EncodingDoesNotDependOnTheRestOfTheBatch) {
  auto batch = feature_batch(3, 30, 2);
  auto model = trained_tiny();
  auto lengths = torch::tensor({30, 13, 21}, torch::kLong);
  auto together = model->encode(batch.features, lengths);
  for (int64_t b = 0; b < 3; ++b) {
    const int64_t L = lengths[b].item<int64_t>();
    auto alone = model->encode(batch.features.narrow(0, b, 1).narrow(1, 0, L));
    const int64_t n = alone.size(1);
    EXPECT_TRUE(torch::equal(together[b].narrow(0, 0, n), alone[0])) << "sequence " << b;
  }
  // The padding replicates the last real frame: garbage after a sequence's end changes nothing.
  auto noisy = batch.features.clone();
  auto gen = seeded_generator(3);
  noisy[1].narrow(0, 13, 17).normal_(0.0, 1.0, gen);
  EXPECT_TRUE(torch::equal(model->encode(noisy, lengths), together));
}

TEST(Tokenizer, DecodeTreatsAbsentLayersAsZeroContribution) {
  auto batch = feature_batch(2, 16, 3);
  auto model = trained_tiny();
  auto tokens = model->encode(batch.features);  // [2, 4, 3]
  auto absent = tokens.clone();
  absent.select(2, 2).fill_(-1);
  // Make a code that no token uses a zero vector, and decode with it instead of -1.
  auto usage = code_usage(tokens, model->n_codes())[2];  // [n_codes]
  const int64_t unused = usage.eq(0).nonzero()[0][0].item<int64_t>();
  {
    torch::NoGradGuard no_grad;
    model->quantizer->layer(2)->codebook[unused].zero_();
  }
  auto zero_code = tokens.clone();
  zero_code.select(2, 2).fill_(unused);
  EXPECT_TRUE(torch::equal(model->decode(absent), model->decode(zero_code)));
  EXPECT_TRUE(torch::equal(model->decode(absent), model->decode(tokens.narrow(2, 0, 2))));
  EXPECT_FALSE(torch::equal(model->decode(absent), model->decode(tokens)));
}

TEST(Tokenizer, ForwardReturnsReconstructionTokensAndNamedLosses) {
  auto batch = feature_batch(2, 18, 4);
  RvqVae model(tiny_config());
  auto gen = seeded_generator(4);
  model->train();
  auto lengths = torch::tensor({18, 10}, torch::kLong);
  auto out = model->forward(batch.features, batch.normalizer.mean(), batch.normalizer.std(), gen,
                            lengths, 3);
  EXPECT_EQ(out.reconstruction.sizes(), batch.features.sizes());
  EXPECT_EQ(out.tokens.sizes(), (std::vector<int64_t>{2, 5, 3}));
  EXPECT_TRUE(out.tokens[1].narrow(0, 3, 2).eq(-1).all().item<bool>());
  EXPECT_EQ(out.n_active_layers, 3);
  auto values = out.losses.values();
  ASSERT_EQ(values.size(), 8u);
  double weighted = 0;
  const auto& w = model->config().loss;
  const double weights[] = {w.reconstruction, w.commitment, w.velocity, w.foot_contact,
                            w.bone_length, w.trajectory, w.hands};
  for (size_t i = 0; i < 7; ++i) {
    EXPECT_TRUE(std::isfinite(values[i].second)) << values[i].first;
    EXPECT_GE(values[i].second, 0.0) << values[i].first;
    weighted += weights[i] * values[i].second;
  }
  EXPECT_NEAR(values[7].second, weighted, 1e-4 * std::max(1.0, weighted));
  out.losses.total.backward();
  for (const auto& p : model->parameters()) ASSERT_TRUE(p.grad().defined());
}

TEST(Tokenizer, LossesVanishForAPerfectPredictionAndPenaliseFootSliding) {
  auto batch = feature_batch(2, 12, 5);
  const auto& mean = batch.normalizer.mean();
  const auto& std = batch.normalizer.std();
  auto zero = torch::zeros({});
  auto perfect = tokenizer_losses(batch.features, batch.features, zero, mean, std, LossConfig());
  EXPECT_NEAR(perfect.reconstruction.item<double>(), 0.0, 1e-7);
  EXPECT_NEAR(perfect.velocity.item<double>(), 0.0, 1e-6);
  EXPECT_NEAR(perfect.bone_length.item<double>(), 0.0, 1e-6);
  EXPECT_NEAR(perfect.trajectory.item<double>(), 0.0, 1e-6);
  EXPECT_NEAR(perfect.hands.item<double>(), 0.0, 1e-6);
  // Every frame in contact: sliding the left foot along x raises the foot-contact term.
  auto raw = batch.normalizer.denormalize(batch.features);
  raw.narrow(-1, 258, 4).fill_(1.0);
  auto target = batch.normalizer.normalize(raw);
  auto still = tokenizer_losses(target, target, zero, mean, std, LossConfig());
  auto sliding = raw.clone();
  sliding.select(-1, 3 * l_foot).add_(torch::arange(12, torch::kFloat).unsqueeze(0) * 0.05);
  auto slid =
      tokenizer_losses(batch.normalizer.normalize(sliding), target, zero, mean, std, LossConfig());
  EXPECT_GT(slid.foot_contact.item<double>(), still.foot_contact.item<double>() + 0.01);
  EXPECT_GT(slid.velocity.item<double>(), 0.0);
}

// The hands term sees a wrist that is off by 5 cm, and only a wrist: moving a knee leaves it at 0.
TEST(Tokenizer, HandsTermMeasuresTheWristsOnly) {
  auto batch = feature_batch(2, 12, 8);
  const auto& mean = batch.normalizer.mean();
  const auto& std = batch.normalizer.std();
  auto zero = torch::zeros({});
  auto raw = batch.normalizer.denormalize(batch.features);
  auto moved = [&](int joint) {
    auto m = raw.clone();
    m.select(-1, 3 * joint + 1).add_(0.05);
    return tokenizer_losses(batch.normalizer.normalize(m), batch.features, zero, mean, std, LossConfig()).hands;
  };
  const double pos_scale = std.narrow(0, 0, 66).mean().item<double>();
  EXPECT_NEAR(moved(r_wrist).item<double>(), 0.05 / pos_scale / 6.0, 1e-4);  // one of 2 x 3 values
  EXPECT_NEAR(moved(l_knee).item<double>(), 0.0, 1e-6);
}

TEST(Tokenizer, TrainingIsReproducibleFromTheSeeds) {
  auto batch = feature_batch(2, 16, 6);
  auto run = [&] {
    torch::manual_seed(21);
    RvqVae model(tiny_config());
    model->train();
    auto gen = seeded_generator(22);
    torch::optim::Adam optim(model->parameters(), torch::optim::AdamOptions(1e-3));
    torch::Tensor loss;
    for (int i = 0; i < 3; ++i) {
      optim.zero_grad();
      loss = model->forward(batch.features, batch.normalizer.mean(), batch.normalizer.std(), gen)
                 .losses.total;
      loss.backward();
      optim.step();
    }
    return std::make_pair(loss.item<double>(), model->quantizer->layer(1)->codebook.clone());
  };
  auto a = run(), b = run();
  EXPECT_EQ(a.first, b.first);
  EXPECT_TRUE(torch::equal(a.second, b.second));
}

// A tiny model fits one batch of four 32-frame windows: the reconstruction loss (smooth L1 on
// normalised features, eval mode, all layers) starts near 0.36 and must end below 0.08
// (0.044 when written).
TEST(Tokenizer, TinyModelOverfitsOneBatch) {
  auto batch = feature_batch(4, 32, 7);
  auto config = tiny_config();
  config.conv.width = 64;
  config.quantizer.quantize_dropout_prob = 0.0;
  torch::manual_seed(31);
  RvqVae model(config);
  auto gen = seeded_generator(32);
  torch::optim::Adam optim(model->parameters(), torch::optim::AdamOptions(3e-3));
  const auto& mean = batch.normalizer.mean();
  const auto& std = batch.normalizer.std();
  double initial = 0;
  model->train();
  for (int step = 0; step < 300; ++step) {
    optim.zero_grad();
    auto out = model->forward(batch.features, mean, std, gen);
    if (step == 0) initial = out.losses.reconstruction.item<double>();
    out.losses.total.backward();
    optim.step();
  }
  model->eval();
  torch::NoGradGuard no_grad;
  auto final_loss =
      model->forward(batch.features, mean, std, gen).losses.reconstruction.item<double>();
  RecordProperty("initial_reconstruction", std::to_string(initial));
  RecordProperty("final_reconstruction", std::to_string(final_loss));
  std::printf("overfit: reconstruction %.4f -> %.4f\n", initial, final_loss);
  EXPECT_LT(final_loss, 0.08);
}

TEST(Tokenizer, RefusesBadInputs) {
  RvqVae model(tiny_config());
  auto features = torch::zeros({2, 8, 262});
  EXPECT_THROW(model->encode(torch::zeros({2, 8, 261})), InvalidArgument);
  EXPECT_THROW(model->encode(features, torch::tensor({9, 8}, torch::kLong)), InvalidArgument);
  EXPECT_THROW(model->encode(features, torch::tensor({0, 8}, torch::kLong)), InvalidArgument);
  EXPECT_THROW(model->encode(features, torch::tensor({8}, torch::kLong)), InvalidArgument);
  auto nan = features.clone();
  nan[0][0][0] = NAN;
  EXPECT_THROW(model->encode(nan), InvalidArgument);
  EXPECT_THROW(model->decode(torch::zeros({2, 3}, torch::kLong)), InvalidArgument);
  EXPECT_THROW(model->decode(torch::full({1, 2, 3}, 32, torch::kLong)), InvalidArgument);
  EXPECT_THROW(model->decode(torch::zeros({1, 2, 4}, torch::kLong)), InvalidArgument);
  auto bad = tiny_config();
  bad.conv.width = 0;
  EXPECT_THROW(RvqVae{bad}, InvalidArgument);
}

}  // namespace
}  // namespace hitmm
