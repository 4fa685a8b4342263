#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "hitmm/model/crossover.h"
#include "hitmm/model/masking.h"
#include "hitmm/tokenizer/quantizer.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

constexpr int64_t n_codes = 32;

torch::Tensor random_tokens(int64_t batch, int64_t length, uint64_t seed) {
  auto gen = seeded_generator(seed);
  return at::randint(n_codes, {batch, length}, gen, torch::TensorOptions().dtype(torch::kLong));
}

TEST(Masking, CountsFollowTheCosineSchedule) {
  auto lengths = longs({10, 10, 10, 3, 3, 20});
  auto tau = torch::tensor({0.0, 0.5, 0.999, 0.0, 0.98, 1.0 / 3.0}, torch::kDouble);
  auto gen = seeded_generator(1);
  auto masked = mask_for_training(random_tokens(6, 40, 2), lengths, n_codes, gen, {}, tau);
  for (int64_t b = 0; b < 6; ++b) {
    const double real = 2.0 * lengths[b].item<int64_t>();
    const double expected = std::max(1.0, std::nearbyint(std::cos(M_PI * tau[b].item<double>() / 2) * real));
    EXPECT_EQ(masked.n_masked[b].item<int64_t>(), static_cast<int64_t>(expected)) << "sample " << b;
    EXPECT_EQ(masked.selected[b].sum().item<int64_t>(), static_cast<int64_t>(expected)) << "sample " << b;
  }
  EXPECT_EQ(masked.n_masked[0].item<int64_t>(), 20);  // tau = 0: everything
  EXPECT_EQ(masked.n_masked[2].item<int64_t>(), 1);   // tau ~ 1: at least one
  // Pads are never selected and always read [PAD].
  auto real = interleaved_real_mask(lengths, 40);
  EXPECT_FALSE(masked.selected.logical_and(real.logical_not()).any().item<bool>());
  EXPECT_TRUE(masked.input.masked_select(real.logical_not()).eq(pad_token(n_codes)).all().item<bool>());
}

TEST(Masking, ReplacementProportionsAre80_10_10) {
  auto gen = seeded_generator(3);
  auto lengths = torch::full({256}, 30, torch::kLong);
  auto tokens = random_tokens(256, 60, 4);
  auto masked = mask_for_training(tokens, lengths, n_codes, gen);
  auto sel = masked.selected;
  const double n = sel.sum().item<double>();
  ASSERT_GT(n, 5000);
  auto frac = [&](Replacement r) { return masked.replacement.eq(static_cast<int64_t>(r)).sum().item<double>() / n; };
  EXPECT_NEAR(frac(Replacement::mask), 0.8, 0.02);
  EXPECT_NEAR(frac(Replacement::random), 0.1, 0.015);
  EXPECT_NEAR(frac(Replacement::kept), 0.1, 0.015);
  auto is = [&](Replacement r) { return masked.replacement.eq(static_cast<int64_t>(r)); };
  EXPECT_TRUE(masked.input.masked_select(is(Replacement::mask)).eq(mask_token(n_codes)).all().item<bool>());
  EXPECT_TRUE(torch::equal(masked.input.masked_select(is(Replacement::kept)), tokens.masked_select(is(Replacement::kept))));
  EXPECT_TRUE(masked.input.masked_select(is(Replacement::random)).lt(n_codes).all().item<bool>());
  EXPECT_TRUE(torch::equal(masked.input.masked_select(sel.logical_not()), tokens.masked_select(sel.logical_not())));
  // tau ~ U(0, 1): the mean masked fraction is E[cos(pi tau / 2)] = 2 / pi.
  EXPECT_NEAR(n / (256.0 * 60.0), 2.0 / M_PI, 0.05);
}

// Region masks select only inside one contiguous stretch of one or both persons' timelines, as
// temporal editing masks them; with region_prob 0 nothing changes.
TEST(Masking, RegionMasksSelectOneContiguousStretch) {
  auto tokens = random_tokens(512, 40, 6);
  auto lengths = torch::full({512}, 20, torch::kLong);
  MaskingOptions regions;
  regions.region_prob = 1.0;
  auto gen = seeded_generator(4);
  auto masked = mask_for_training(tokens, lengths, n_codes, gen, regions);
  int one_person = 0;
  for (int64_t b = 0; b < 512; ++b) {
    auto sel = masked.selected[b].view({20, 2});  // [time, person]
    auto times = sel.any(1).nonzero().view(-1);
    ASSERT_GT(times.numel(), 0);
    const int64_t first = times.min().item<int64_t>(), last = times.max().item<int64_t>();
    EXPECT_LE(last - first + 1, 14) << "a region spans at most 70% of the 20 steps";
    const bool p1 = sel.select(1, 0).any().item<bool>(), p2 = sel.select(1, 1).any().item<bool>();
    one_person += p1 != p2;
  }
  EXPECT_NEAR(one_person / 512.0, 0.5, 0.08) << "half the regions hold one person";
  auto g1 = seeded_generator(4), g2 = seeded_generator(4);
  MaskingOptions off;
  EXPECT_TRUE(torch::equal(mask_for_training(tokens, lengths, n_codes, g1, off).selected,
                           mask_for_training(tokens, lengths, n_codes, g2).selected));
  MaskingOptions bad;
  bad.region_prob = 1.5;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

// Reaction masks regenerate one person against the other kept whole: at tau = 0 every real
// position of one person (either, about evenly) is selected and none of the other's; pads never.
TEST(Masking, ReactionMasksSelectOnePersonsWholeTimeline) {
  auto tokens = random_tokens(400, 40, 8);
  auto lengths = torch::randint(1, 21, {400}, seeded_generator(3), torch::kLong);
  MaskingOptions reactions;
  reactions.reaction_prob = 1.0;
  auto gen = seeded_generator(5);
  auto masked = mask_for_training(tokens, lengths, n_codes, gen, reactions, torch::zeros({400}, torch::kDouble));
  int second = 0;
  for (int64_t b = 0; b < 400; ++b) {
    const int64_t n = lengths[b].item<int64_t>();
    auto sel = masked.selected[b].view({20, 2});  // [time, person]
    const bool p1 = sel.select(1, 0).any().item<bool>();
    auto mine = sel.select(1, p1 ? 0 : 1), other = sel.select(1, p1 ? 1 : 0);
    EXPECT_EQ(mine.slice(0, 0, n).sum().item<int64_t>(), n) << "the whole timeline of one person";
    EXPECT_FALSE(mine.slice(0, n, 20).any().item<bool>()) << "never a pad";
    EXPECT_FALSE(other.any().item<bool>()) << "the other person stays context";
    second += p1 ? 0 : 1;
  }
  EXPECT_NEAR(second / 400.0, 0.5, 0.1);
  MaskingOptions bad;
  bad.region_prob = 0.6;
  bad.reaction_prob = 0.5;
  EXPECT_THROW(bad.validate(), InvalidArgument);
}

TEST(Masking, DeterministicUnderASeed) {
  auto tokens = random_tokens(4, 20, 5);
  auto lengths = longs({10, 4, 7, 1});
  auto g1 = seeded_generator(9), g2 = seeded_generator(9);
  auto m1 = mask_for_training(tokens, lengths, n_codes, g1);
  auto m2 = mask_for_training(tokens, lengths, n_codes, g2);
  EXPECT_TRUE(torch::equal(m1.input, m2.input));
  EXPECT_TRUE(torch::equal(m1.selected, m2.selected));
}

TEST(Masking, CrossEntropyCountsOnlyMaskedPositions) {
  torch::manual_seed(0);
  auto logits = torch::randn({2, 6, 5});
  auto targets = longs({0, 1, 2, 3, 4, 0, 1, 1, 1, 1, -1, -1}).view({2, 6});
  auto mask = torch::tensor({true, false, true, false, false, false, true, true, false, false, true, true}).view({2, 6});
  auto loss = masked_cross_entropy(logits, targets, mask);
  auto lp = torch::log_softmax(logits, -1);
  double expected = -(lp[0][0][0] + lp[0][2][2] + lp[1][0][1] + lp[1][1][1]).item<double>() / 4.0;
  EXPECT_NEAR(loss.item<double>(), expected, 1e-5);
  // Changing logits where the mask is false changes nothing.
  auto changed = logits.clone();
  changed.masked_fill_(mask.logical_not().unsqueeze(2), 100.0);
  EXPECT_NEAR(masked_cross_entropy(changed, targets, mask).item<double>(), expected, 1e-5);
  EXPECT_EQ(masked_cross_entropy(logits, targets, torch::zeros({2, 6}, torch::kBool)).item<double>(), 0.0);
  test::expect_error<InvalidArgument>([&] { masked_cross_entropy(logits, targets.narrow(1, 0, 5), mask); }, {"targets"});
}

TEST(Masking, StepUnrollRemasksTheLowestConfidencePredictions) {
  auto tokens = random_tokens(1, 10, 6);
  auto lengths = longs({5});
  auto gen = seeded_generator(7);
  auto first = mask_for_training(tokens, lengths, n_codes, gen, {}, torch::tensor({0.0}, torch::kDouble));
  ASSERT_EQ(first.n_masked.item<int64_t>(), 10);
  // Predict code 3 everywhere with confidence rising with the position.
  auto logits = torch::zeros({1, 10, n_codes});
  for (int64_t i = 0; i < 10; ++i) logits[0][i][3] = static_cast<float>(i);
  auto second = step_unroll(first, logits, lengths, n_codes, 0.5);
  const int64_t expected = static_cast<int64_t>(std::nearbyint(std::cos(M_PI * 0.25) * 10));  // 7
  EXPECT_EQ(second.n_masked.item<int64_t>(), expected);
  for (int64_t i = 0; i < 10; ++i) {
    EXPECT_EQ(second.input[0][i].item<int64_t>(), i < expected ? mask_token(n_codes) : 3) << i;
  }
  EXPECT_TRUE(torch::equal(second.selected, first.selected));
  EXPECT_NEAR(second.tau.item<double>(), 0.5, 1e-12);
}

TEST(Masking, BadArgumentsNameThem) {
  auto gen = seeded_generator(0);
  auto tokens = random_tokens(2, 8, 1);
  test::expect_error<InvalidArgument>([&] { mask_for_training(tokens, longs({5, 1}), n_codes, gen); }, {"lengths"});
  test::expect_error<InvalidArgument>([&] { mask_for_training(tokens.view({16}), longs({4, 1}), n_codes, gen); }, {"tokens"});
  test::expect_error<InvalidArgument>([&] { mask_for_training(tokens + n_codes, longs({4, 4}), n_codes, gen); }, {"tokens must hold codes"});
  test::expect_error<InvalidArgument>([&] { mask_for_training(tokens, longs({4, 4}), n_codes, gen, {}, torch::tensor({0.1})); }, {"tau"});
  MaskingOptions bad;
  bad.mask_prob = 0.95;
  test::expect_error<InvalidArgument>([&] { mask_for_training(tokens, longs({4, 4}), n_codes, gen, bad); }, {"mask_prob"});
}

}  // namespace
}  // namespace hitmm
