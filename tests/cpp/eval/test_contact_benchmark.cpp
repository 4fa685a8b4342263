// `hitmm bench contacts`: the seed list, the prompt's kind matched on the data's captions, and a
// run on a tiny random model with the contact spec of a hand-made data folder.
#include <gtest/gtest.h>

#include "../data/accuracy_test_support.h"
#include "../sample/tiny_model.h"
#include "../test_errors.h"
#include "hitmm/eval/contact_benchmark.h"
#include "hitmm/core/errors.h"

namespace hitmm {
namespace {

TEST(ContactBenchmark, SeedLists) {
  EXPECT_EQ(parse_seed_list("0-9"), (std::vector<uint64_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(parse_seed_list("0,3,5-7"), (std::vector<uint64_t>{0, 3, 5, 6, 7}));
  EXPECT_EQ(parse_seed_list("42"), (std::vector<uint64_t>{42}));
  for (const char* bad : {"", "a", "3-1", "1,,2", "-1", "1-x"}) {
    test::expect_error<InvalidArgument>([&] { parse_seed_list(bad); }, {"seeds", "0-9"});
  }
}

TEST(ContactBenchmark, ThePromptsKindIsTheOneWhoseCaptionsMatch) {
  const auto root = test::handshake_folder();
  double score = 0;
  EXPECT_EQ(kind_for_text("two people shake hands firmly", {root}, &score), "handshake");
  EXPECT_GT(score, 0.5);
  EXPECT_EQ(kind_for_text("one person waves", {root}), "wave");
}

TEST(ContactBenchmark, RunsOnAModelWithTheDatasSpec) {
  ContactBenchmarkOptions o;
  o.model_dir = test::make_tiny_model("contacts");
  o.data = {test::handshake_folder()};
  o.texts = {"two people shake hands", "one person waves"};
  o.seeds = {0, 1};
  o.seconds = 1.0;
  o.sampling.iterations = 2;
  const auto rows = benchmark_contacts(o);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].kind, "handshake");
  EXPECT_TRUE(rows[0].contact_kind);
  EXPECT_EQ(rows[0].generations, 2);
  EXPECT_GE(rows[0].contact_rate, 0.0);
  EXPECT_LE(rows[0].contact_rate, 1.0);
  EXPECT_GT(rows[0].best_median_cm, 0.0);
  EXPECT_NEAR(rows[0].data_pelvis_median_m, 1.0, 1e-4);
  EXPECT_GT(rows[0].pelvis_median_m, 0.0);
  EXPECT_EQ(rows[1].kind, "wave");
  EXPECT_FALSE(rows[1].contact_kind);
  const auto text = format_contact_benchmark(rows);
  EXPECT_NE(text.find("\"two people shake hands\" -> kind handshake"), std::string::npos) << text;
  EXPECT_NE(text.find("the data has no contacts for kind wave"), std::string::npos) << text;
}

TEST(ContactBenchmark, BadOptionsAreRefused) {
  ContactBenchmarkOptions o;
  test::expect_error<InvalidArgument>([&] { benchmark_contacts(o); }, {"data"});
  o.data = {test::handshake_folder()};
  o.kinds = {"handshake"};
  test::expect_error<InvalidArgument>([&] { benchmark_contacts(o); }, {"kinds", "one per text"});
  o.kinds.clear();
  o.seeds.clear();
  test::expect_error<InvalidArgument>([&] { benchmark_contacts(o); }, {"seeds"});
}

}  // namespace
}  // namespace hitmm
