// The mask and residual samplers and code sampling, on tiny random transformers.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/model/crossover.h"
#include "hitmm/model/masking.h"
#include "hitmm/core/errors.h"
#include "hitmm/sample/mask_sampler.h"
#include "hitmm/sample/residual_sampler.h"
#include "hitmm/sample/token_sampling.h"
#include "hitmm/tokenizer/quantizer.h"

namespace hitmm {
namespace {

Tmt tiny_tmt() {
  torch::manual_seed(1);
  TmtConfig c;
  c.latent = 32;
  c.layers = 1;
  c.heads = 2;
  c.ff = 64;
  c.n_codes = 16;
  c.cond_dim = 8;
  c.max_tokens = 40;
  Tmt tmt(c);
  tmt->eval();
  return tmt;
}

Trt tiny_trt(int64_t filled_layers = 0) {
  torch::manual_seed(2);
  TrtConfig c;
  c.filled_layers = filled_layers;
  c.latent = 32;
  c.layers = 1;
  c.heads = 2;
  c.ff = 64;
  c.n_codes = 16;
  c.n_quantizers = 3;
  c.cond_dim = 8;
  c.max_tokens = 40;
  Trt trt(c);
  trt->eval();
  return trt;
}

TEST(TokenSampling, ZeroTemperatureAndTopOneAreTheArgmax) {
  auto logits = torch::randn({2, 5, 16});
  auto gen = seeded_generator(1);
  auto greedy = sample_codes(logits, 0.0, 0, gen);
  EXPECT_TRUE(greedy.codes.equal(logits.argmax(-1)));
  EXPECT_TRUE(sample_codes(logits, 1.0, 1, gen).codes.equal(logits.argmax(-1)));
  auto p = torch::softmax(logits, -1).amax(-1);
  EXPECT_TRUE(torch::allclose(greedy.confidence, p));
  auto a = sample_codes(logits, 1.0, 0, seeded_generator(9)).codes;
  auto b = sample_codes(logits, 1.0, 0, seeded_generator(9)).codes;
  EXPECT_TRUE(a.equal(b));
  EXPECT_THROW(sample_codes(logits, -1.0, 0, gen), InvalidArgument);
  EXPECT_THROW(sample_codes(logits, 1.0, -2, gen), InvalidArgument);
}

TEST(MaskSampler, RemaskCountsFollowTheCosineSchedule) {
  auto m = torch::tensor({40, 7, 1}, torch::kLong);
  const int64_t I = 12;
  auto previous = m.clone();
  for (int64_t i = 0; i < I; ++i) {
    auto n = remask_counts(m, i, I);
    const double t = static_cast<double>(i) / (I - 1);
    EXPECT_EQ(n[0].item<int64_t>(), std::max<int64_t>(1, std::llround(40 * std::cos(M_PI / 2 * t)))) << i;
    EXPECT_TRUE((n <= previous).all().item<bool>()) << i;  // never more than the iteration before
    EXPECT_TRUE((n >= 1).all().item<bool>());
    previous = n;
  }
  EXPECT_TRUE(remask_counts(m, 0, I).equal(m));                           // all masked first
  EXPECT_TRUE(remask_counts(m, I - 1, I).equal(torch::ones({3}, torch::kLong)));  // one at the end
  EXPECT_TRUE(remask_counts(m, 0, 1).equal(m));
}

TEST(MaskSampler, FillsEveryEditablePositionAndKeepsTheRest) {
  c10::InferenceMode guard;
  auto tmt = tiny_tmt();
  auto lengths = torch::tensor({6, 4}, torch::kLong);
  auto known = torch::randint(0, 16, {2, 12}, torch::kLong);
  auto editable = torch::zeros({2, 12}, torch::kBool);
  editable[0].narrow(0, 4, 6).fill_(true);  // positions 4..9 of sample 0
  editable[1].narrow(0, 0, 8).fill_(true);  // all of sample 1's real positions
  auto cond = torch::randn({2, 8});
  SamplingOptions o;
  int64_t calls = 0;
  auto out = sample_base_layer(tmt, cond, lengths, known, editable, o, seeded_generator(4),
                               [&](int64_t i, int64_t I) { EXPECT_EQ(I, o.iterations); calls = i; return true; });
  EXPECT_EQ(calls, o.iterations);
  auto real = interleaved_real_mask(lengths, 12);
  EXPECT_TRUE(out.masked_select(~editable & real).equal(known.masked_select(~editable & real)));
  EXPECT_TRUE(out.masked_select(~real).eq(pad_token(16)).all().item<bool>());
  auto codes = out.masked_select(editable & real);
  EXPECT_TRUE((codes.ge(0) & codes.lt(16)).all().item<bool>());
  auto again = sample_base_layer(tmt, cond, lengths, known, editable, o, seeded_generator(4));
  EXPECT_TRUE(out.equal(again));
}

TEST(MaskSampler, CancelledByTheCallbackAndOptionsChecked) {
  c10::InferenceMode guard;
  auto tmt = tiny_tmt();
  auto lengths = torch::tensor({3}, torch::kLong);
  auto known = torch::zeros({1, 6}, torch::kLong);
  auto editable = torch::ones({1, 6}, torch::kBool);
  auto cond = torch::randn({1, 8});
  EXPECT_THROW(sample_base_layer(tmt, cond, lengths, known, editable, {}, seeded_generator(1),
                                 [](int64_t, int64_t) { return false; }),
               Cancelled);
  SamplingOptions bad;
  bad.iterations = 0;
  EXPECT_THROW(sample_base_layer(tmt, cond, lengths, known, editable, bad, seeded_generator(1)), InvalidArgument);
  bad = {};
  bad.cfg_tmt = -1;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

// With argmax codes (temperature 0) the seed has nothing to draw, unless choice noise reorders
// which positions are kept first: then seeds differ, and each seed still repeats exactly.
TEST(MaskSampler, ChoiceNoiseReordersDecisionsAndStaysSeeded) {
  c10::InferenceMode guard;
  auto tmt = tiny_tmt();
  auto lengths = torch::tensor({10, 10}, torch::kLong);
  auto known = torch::zeros({2, 20}, torch::kLong);
  auto editable = torch::ones({2, 20}, torch::kBool);
  auto cond = torch::randn({2, 8});
  SamplingOptions o;
  o.temperature = 0.0;
  o.iterations = 6;
  auto run = [&](uint64_t seed) { return sample_base_layer(tmt, cond, lengths, known, editable, o, seeded_generator(seed)); };
  auto plain = run(1);
  for (uint64_t seed = 2; seed < 6; ++seed) EXPECT_TRUE(run(seed).equal(plain)) << seed;
  o.choice_noise = 20.0;
  auto noisy = run(1);
  EXPECT_TRUE(run(1).equal(noisy));
  int64_t differing = 0;
  for (uint64_t seed = 2; seed < 6; ++seed) differing += run(seed).equal(noisy) ? 0 : 1;
  EXPECT_GT(differing, 0);
  o.choice_noise = -1.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o.choice_noise = 51.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

TEST(ResidualSampler, KnownLayersKeptOutsideTheEditAndPadsAbsent) {
  c10::InferenceMode guard;
  auto trt = tiny_trt();
  auto lengths = torch::tensor({5, 3}, torch::kLong);
  auto base = torch::randint(0, 16, {2, 10}, torch::kLong);
  auto known = torch::randint(0, 16, {2, 10, 3}, torch::kLong);
  auto editable = torch::zeros({2, 10}, torch::kBool);
  editable.narrow(1, 2, 4).fill_(true);
  auto cond = torch::randn({2, 8});
  auto out = sample_residual_layers(trt, cond, lengths, base, known, editable, {}, seeded_generator(2));
  ASSERT_EQ(out.sizes(), (std::vector<int64_t>{2, 10, 3}));
  auto real = interleaved_real_mask(lengths, 10);
  EXPECT_TRUE(out.select(2, 0).masked_select(real).equal(base.masked_select(real)));
  auto keep = (~editable & real).unsqueeze(-1).expand({2, 10, 3}).clone();
  keep.select(2, 0).fill_(false);
  EXPECT_TRUE(out.masked_select(keep).equal(known.masked_select(keep)));
  EXPECT_TRUE(out.masked_select((~real).unsqueeze(-1).expand({2, 10, 3})).eq(-1).all().item<bool>());
  auto fresh = out.narrow(2, 1, 2).masked_select((editable & real).unsqueeze(-1).expand({2, 10, 2}));
  EXPECT_TRUE((fresh.ge(0) & fresh.lt(16)).all().item<bool>());
}

// A TRT that fills layer 1 only leaves layer 2 absent where it generates and keeps the known
// codes of every layer elsewhere.
TEST(ResidualSampler, LayersAboveTheFilledOnesStayAbsent) {
  c10::InferenceMode guard;
  auto trt = tiny_trt(1);
  auto lengths = torch::tensor({5}, torch::kLong);
  auto base = torch::randint(0, 16, {1, 10}, torch::kLong);
  auto known = torch::randint(0, 16, {1, 10, 3}, torch::kLong);
  auto editable = torch::zeros({1, 10}, torch::kBool);
  editable.narrow(1, 0, 6).fill_(true);
  auto out = sample_residual_layers(trt, torch::randn({1, 8}), lengths, base, known, editable, {},
                                    seeded_generator(3));  // [1, 10, 3]
  auto first = out.select(2, 1).narrow(1, 0, 6), second = out.select(2, 2);
  EXPECT_TRUE((first.ge(0) & first.lt(16)).all().item<bool>());
  EXPECT_TRUE(second.narrow(1, 0, 6).eq(-1).all().item<bool>());
  auto kept = out.narrow(1, 6, 4);  // [1, 4, 3] outside the edit
  EXPECT_TRUE(kept.select(2, 0).equal(base.narrow(1, 6, 4)));
  EXPECT_TRUE(kept.narrow(2, 1, 2).equal(known.narrow(1, 6, 4).narrow(2, 1, 2)));
}

}  // namespace
}  // namespace hitmm
