#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hitmm/core/errors.h"
#include "hitmm/model/masking.h"
#include "hitmm/model/transition_splice.h"
#include "hitmm/tokenizer/quantizer.h"
#include "model_test_support.h"

namespace hitmm {
namespace {

constexpr int64_t kRows = 64, kSteps = 30;

// Row b holds the codes 1000 b + position, so every spliced token tells where it came from.
torch::Tensor labelled_tokens(int64_t batch, int64_t length) {
  return (torch::arange(batch, torch::kLong).unsqueeze(1) * 1000 + torch::arange(length, torch::kLong).unsqueeze(0));
}

// kRows labelled rows of 2 * kSteps tokens, lengths in [min_length, kSteps], random person orders.
struct LabelledBatch {
  torch::Tensor tokens, lengths, swap;
};
LabelledBatch labelled_batch(int64_t min_length) {
  return {labelled_tokens(kRows, 2 * kSteps), torch::randint(min_length, kSteps + 1, {kRows}, seeded_generator(2), torch::kLong),
          torch::rand({kRows}, seeded_generator(3)).lt(0.5)};
}

// A spliced row is another row's tokens of the same person order next to its own, contiguous on
// both sides of one seam; the region is exactly its own part, both persons.
TEST(TransitionSplice, ARowBecomesAnotherRowsTokensThenItsOwnAndOnlyItsOwnPartIsTheRegion) {
  const int64_t B = kRows;
  const auto [tokens, lengths, swap] = labelled_batch(6);
  auto gen = seeded_generator(4);
  auto out = splice_transitions(tokens, lengths, swap, gen, 1.0);
  int suffixes = 0, prefixes = 0;
  for (int64_t i = 0; i < B; ++i) {
    const int64_t len = lengths[i].item<int64_t>();
    auto row = out.tokens[i].slice(0, 0, 2 * len);
    auto source = row.div(1000, "floor");
    auto own = source.eq(i);
    ASSERT_TRUE(torch::equal(own, out.region[i].slice(0, 0, 2 * len))) << "row " << i;
    EXPECT_FALSE(out.region[i].slice(0, 2 * len).any().item<bool>()) << "pads are never region";
    EXPECT_TRUE(torch::equal(out.tokens[i].slice(0, 2 * len), tokens[i].slice(0, 2 * len))) << "pads as they were";
    const int64_t c = len - own.sum().item<int64_t>() / 2;  // the other row's tokens per person
    ASSERT_GE(c, 1);
    ASSERT_LT(c, len);
    EXPECT_EQ(own.sum().item<int64_t>() % 2, 0) << "both persons at each time step";
    const int64_t j = source.masked_select(own.logical_not())[0].item<int64_t>();
    EXPECT_EQ(swap[j].item<bool>(), swap[i].item<bool>()) << "the same person order";
    EXPECT_TRUE(source.masked_select(own.logical_not()).eq(j).all().item<bool>()) << "one other row";
    auto positions = row.remainder(1000);
    const int64_t nj = lengths[j].item<int64_t>();
    if (own[0].item<bool>()) {  // own end, then the other's start
      ++prefixes;
      EXPECT_TRUE(torch::equal(positions.slice(0, 0, 2 * (len - c)), torch::arange(2 * c, 2 * len, torch::kLong)));
      EXPECT_TRUE(torch::equal(positions.slice(0, 2 * (len - c)), torch::arange(0, 2 * c, torch::kLong)));
    } else {  // the other's end, then own start
      ++suffixes;
      EXPECT_TRUE(torch::equal(positions.slice(0, 0, 2 * c), torch::arange(2 * (nj - c), 2 * nj, torch::kLong)));
      EXPECT_TRUE(torch::equal(positions.slice(0, 2 * c), torch::arange(0, 2 * (len - c), torch::kLong)));
    }
  }
  EXPECT_GT(suffixes, 16);
  EXPECT_GT(prefixes, 16);
}

// A partner swap keeps one place on the timeline of the row and takes the other place's tokens
// from one other row of the same person order and at least its length (its first tokens); the
// region is one contiguous stretch of the kept place only.
TEST(TransitionSplice, APartnerSwapKeepsOnePersonAndTakesTheOtherFromAnotherRow) {
  const int64_t B = kRows;
  const auto [tokens, lengths, swap] = labelled_batch(4);
  auto gen = seeded_generator(7);
  auto out = swap_partners(tokens, lengths, swap, gen, 1.0);
  int swapped = 0, second_kept = 0;
  for (int64_t i = 0; i < B; ++i) {
    const int64_t len = lengths[i].item<int64_t>();
    auto row = out.tokens[i].slice(0, 0, 2 * len).view({len, 2});  // [time, place]
    auto region = out.region[i].slice(0, 0, 2 * len).view({len, 2});
    EXPECT_FALSE(out.region[i].slice(0, 2 * len).any().item<bool>());
    if (!region.any().item<bool>()) {
      EXPECT_TRUE(torch::equal(out.tokens[i], tokens[i])) << "a row left alone is as it was";
      continue;
    }
    ++swapped;
    const int64_t kept = region.select(1, 0).any().item<bool>() ? 0 : 1, other = 1 - kept;
    EXPECT_FALSE(region.select(1, other).any().item<bool>()) << "row " << i;
    EXPECT_TRUE(torch::equal(row.select(1, kept), tokens[i].slice(0, 0, 2 * len).view({len, 2}).select(1, kept)));
    const int64_t j = row[0][other].item<int64_t>() / 1000;
    EXPECT_NE(j, i);
    EXPECT_EQ(swap[j].item<bool>(), swap[i].item<bool>());
    EXPECT_GE(lengths[j].item<int64_t>(), len);
    EXPECT_TRUE(torch::equal(row.select(1, other), tokens[j].slice(0, 0, 2 * len).view({len, 2}).select(1, other)));
    auto times = region.select(1, kept).nonzero().view(-1);
    const int64_t first = times.min().item<int64_t>(), last = times.max().item<int64_t>();
    EXPECT_EQ(last - first + 1, times.numel()) << "one contiguous stretch";
    EXPECT_GE(times.numel(), std::max<int64_t>(1, static_cast<int64_t>(0.3 * len) - 1));
    second_kept += kept;
  }
  EXPECT_GT(swapped, 48);
  EXPECT_GT(second_kept, swapped / 4);
  EXPECT_LT(second_kept, 3 * swapped / 4);
}

// With probability 0 nothing changes and nothing is drawn; the region then leaves the drawn masks alone.
TEST(TransitionSplice, OffChangesNothingAndMasksStayAsDrawn) {
  auto tokens = torch::randint(32, {8, 20}, seeded_generator(1), torch::kLong);
  auto lengths = torch::full({8}, 10, torch::kLong);
  auto g1 = seeded_generator(5), g2 = seeded_generator(5);
  auto out = splice_transitions(tokens, lengths, {}, g1, 0.0);
  EXPECT_TRUE(torch::equal(out.tokens, tokens));
  EXPECT_FALSE(out.region.any().item<bool>());
  auto partners = swap_partners(tokens, lengths, {}, g1, 0.0);
  EXPECT_TRUE(torch::equal(partners.tokens, tokens));
  EXPECT_FALSE(partners.region.any().item<bool>());
  auto a = mask_for_training(tokens, lengths, 32, g1, {}, {}, out.region);
  auto b = mask_for_training(tokens, lengths, 32, g2);
  EXPECT_TRUE(torch::equal(a.selected, b.selected));
  EXPECT_THROW(splice_transitions(tokens, lengths, {}, g1, 1.5), InvalidArgument);
}

// A given region confines the selection: at tau = 0 exactly its positions are selected.
TEST(TransitionSplice, AGivenRegionIsWhatTheMaskingSelects) {
  auto tokens = torch::randint(32, {16, 40}, seeded_generator(1), torch::kLong);
  auto lengths = torch::randint(8, 21, {16}, seeded_generator(2), torch::kLong);
  auto gen = seeded_generator(6);
  auto spliced = splice_transitions(tokens, lengths, {}, gen, 1.0);
  auto masked = mask_for_training(spliced.tokens, lengths, 32, gen, {}, torch::zeros({16}, torch::kDouble), spliced.region);
  EXPECT_TRUE(torch::equal(masked.selected, spliced.region));
}

}  // namespace
}  // namespace hitmm
