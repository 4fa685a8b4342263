// `hitmm bench modifiers`: the data's checks and the generated ones come from the same clips and
// captions, one generation per clip and seed, the same seeds giving the same figures.
#include <gtest/gtest.h>

#include "../data/accuracy_test_support.h"
#include "../sample/tiny_model.h"
#include "../test_errors.h"
#include "hitmm/core/errors.h"
#include "hitmm/eval/modifier_benchmark.h"

namespace hitmm {
namespace {

// Four handshakes whose captions ask for slowly, quickly, the left hand and nothing.
std::string modifier_folder() {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("hitmm_modifier_data_" + std::to_string(::getpid()));
  if (fs::exists(root / "kinds.tsv")) return root.string();
  const char* captions[] = {"two people shake hands slowly", "two people shake hands quickly",
                            "two people shake hands with the left hand", "two people shake hands"};
  std::string kinds, ids;
  for (int i = 0; i < 4; ++i) {
    const std::string id = "clip" + std::to_string(i);
    const auto joints = test::hands_meet(test::face_to_face(40 + 20 * i), 10, 30, 1.0);
    write_interhuman_clip(root.string(), id, Interaction::from_joints(joints, captions[i]), {captions[i]});
    kinds += id + "\thandshake\n";
    ids += id + "\n";
  }
  for (const char* split : {"train.txt", "val.txt", "test.txt"}) write_file_atomic((root / split).string(), ids);
  write_file_atomic((root / "ignore_list.txt").string(), "");
  write_file_atomic((root / "contacts.tsv").string(), "");
  write_file_atomic((root / "kinds.tsv").string(), kinds);
  return root.string();
}

const ModifierCheck& check_named(const std::vector<ModifierCheck>& checks, const std::string& modifier,
                                 const std::string& measure) {
  for (const auto& c : checks)
    if (c.modifier == modifier && c.measure == measure) return c;
  throw std::runtime_error("no check " + modifier + " / " + measure);
}

TEST(ModifierBenchmark, GradesTheDataAndOneGenerationPerClipAndSeed) {
  ModifierBenchmarkOptions o;
  o.model_dir = test::make_tiny_model("modifiers");
  o.data = modifier_folder();
  o.seeds = {0, 1};
  o.sampling.iterations = 2;
  const auto r = benchmark_modifiers(o);
  EXPECT_EQ(r.clips, 4);
  EXPECT_EQ(r.generations, 8);
  EXPECT_EQ(r.captions, "annots");
  ASSERT_EQ(r.data.size(), r.generated.size());
  const auto& data_speed = check_named(r.data, "slowly (a) vs quickly (b)", "clip duration (s)");
  const auto& made_speed = check_named(r.generated, "slowly (a) vs quickly (b)", "clip duration (s)");
  EXPECT_EQ(data_speed.n_a, 1);
  EXPECT_EQ(data_speed.n_b, 1);
  EXPECT_EQ(made_speed.n_a, 2);  // one "slowly" clip, two seeds
  EXPECT_EQ(made_speed.n_b, 2);
  EXPECT_NEAR(data_speed.value_a, 40 / 30.0, 1e-9);  // the data's own clip lengths
  EXPECT_NEAR(data_speed.value_b, 60 / 30.0, 1e-9);
  EXPECT_EQ(check_named(r.generated, "with the left hand / leg", "named wrist (ankle) moves further from its start").n_a, 2);

  const auto again = benchmark_modifiers(o);
  for (size_t i = 0; i < r.generated.size(); ++i) {
    EXPECT_EQ(again.generated[i].value_a, r.generated[i].value_a) << r.generated[i].modifier;
    EXPECT_EQ(again.generated[i].value_b, r.generated[i].value_b) << r.generated[i].modifier;
  }
  const auto table = format_modifier_benchmark(r);
  EXPECT_NE(table.find("| slowly (a) vs quickly (b) | clip duration (s) | 1 / 1"), std::string::npos) << table;
  EXPECT_NE(modifier_benchmark_json(r).find("\"generations\": 8"), std::string::npos);

  o.max_clips = 2;
  o.seeds = {0};
  EXPECT_EQ(benchmark_modifiers(o).generations, 2);
}

TEST(ModifierBenchmark, BadOptionsAreRefused) {
  ModifierBenchmarkOptions o;
  test::expect_error<InvalidArgument>([&] { benchmark_modifiers(o); }, {"data"});
  o.data = modifier_folder();
  o.split = "tests";
  test::expect_error<InvalidArgument>([&] { benchmark_modifiers(o); }, {"split", "test_phrasing"});
  o.split = "test";
  o.max_clips = 0;
  test::expect_error<InvalidArgument>([&] { benchmark_modifiers(o); }, {"max_clips", "-1"});
  o.max_clips = -1;
  o.seeds.clear();
  test::expect_error<InvalidArgument>([&] { benchmark_modifiers(o); }, {"seeds"});
}

}  // namespace
}  // namespace hitmm
