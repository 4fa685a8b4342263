// A small generated dataset: the InterHuman layout, read back, splits, stats, determinism.
#include <gtest/gtest.h>

#include <ATen/ATen.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "hitmm/data/data_stats.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/data/synth.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const fs::path& p) {
  std::vector<std::string> out;
  std::istringstream in(read_file(p.string(), hitmm::file_limits::checkpoint));
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("hitmm_synth_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

class SynthDataset : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fresh_dir("small");
    SynthOptions o;
    o.clips = 40;
    o.seed = 99;
    o.threads = 2;
    summary_ = write_synth_dataset(dir_.string(), o);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
  static SynthSummary summary_;
};
fs::path SynthDataset::dir_;
SynthSummary SynthDataset::summary_;

TEST_F(SynthDataset, WritesTheInterHumanLayoutAndReadsBack) {
  EXPECT_EQ(summary_.clips, 40);
  const auto kinds = lines(dir_ / "kinds.tsv");
  ASSERT_EQ(kinds.size(), 40u);
  EXPECT_EQ(kinds.front(), "000000\t" + synth_kinds().front());
  for (int i : {0, 17, 39}) {
    char id[8];
    std::snprintf(id, sizeof id, "%06d", i);
    const SynthClip expected = synth_clip(synth_kind_for({}, i), 99, i);
    const Interaction got = read_interhuman_clip(dir_.string(), id);
    ASSERT_EQ(got.n_frames(), expected.interaction.n_frames());
    at::Tensor want = expected.interaction.joints.clone();
    want.select(-1, 1).sub_(want.select(-1, 1).min());
    EXPECT_TRUE(at::allclose(got.joints, want, 1e-5, 1e-5)) << id;
    EXPECT_EQ(read_captions((dir_ / "annots" / (std::string(id) + ".txt")).string()), expected.captions);
  }
}

TEST_F(SynthDataset, SplitsAreDisjointAndCoverAllIds) {
  std::set<std::string> seen;
  size_t total = 0;
  std::map<std::string, size_t> sizes;
  for (const char* split : {"train.txt", "val.txt", "test.txt"}) {
    const auto ids = lines(dir_ / split);
    sizes[split] = ids.size();
    total += ids.size();
    seen.insert(ids.begin(), ids.end());
  }
  EXPECT_EQ(total, 40u);
  EXPECT_EQ(seen.size(), 40u);
  EXPECT_EQ(*seen.begin(), "000000");
  EXPECT_EQ(*seen.rbegin(), "000039");
  EXPECT_EQ(sizes["val.txt"], 2u);
  EXPECT_EQ(sizes["test.txt"], 4u);
  ASSERT_TRUE(fs::exists(dir_ / "ignore_list.txt"));
  EXPECT_EQ(fs::file_size(dir_ / "ignore_list.txt"), 0u);
}

TEST_F(SynthDataset, StatsPassTheThresholds) {
  const DataStats s = compute_data_stats(dir_.string());
  EXPECT_EQ(s.clips, 40);
  EXPECT_EQ(s.kinds.size(), synth_kinds().size());
  EXPECT_EQ(s.captions, 120);
  EXPECT_GT(s.vocabulary, 80);
  EXPECT_GE(s.handshake_max_cm, 0.0);
  for (const auto& c : check_data_stats(s)) EXPECT_TRUE(c.pass) << c.name << " = " << c.value;
  EXPECT_NE(format_data_stats(s, check_data_stats(s)).find("PASS"), std::string::npos);
}

TEST_F(SynthDataset, PhrasingSplitGradesTheTestClipsWithHeldoutCaptions) {
  const auto test_ids = lines(dir_ / "test.txt");
  EXPECT_EQ(lines(dir_ / "test_phrasing.txt"), test_ids);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "annots_phrasing")) {
    EXPECT_NE(std::find(test_ids.begin(), test_ids.end(), e.path().stem().string()), test_ids.end()) << e.path();
    ++files;
  }
  EXPECT_EQ(files, test_ids.size());
  DatasetOptions o;
  o.root = dir_.string();
  o.split = "test_phrasing";
  const InterHumanDataset phrasing = InterHumanDataset::load(o);
  o.split = "test";
  const InterHumanDataset plain = InterHumanDataset::load(o);
  ASSERT_EQ(phrasing.size(), test_ids.size());
  ASSERT_EQ(plain.size(), test_ids.size());
  for (size_t i = 0; i < phrasing.size(); ++i) {
    EXPECT_EQ(phrasing.clip(i).id, plain.clip(i).id);
    EXPECT_TRUE(at::equal(phrasing.clip(i).joints, plain.clip(i).joints));
    const SynthClip expected = synth_clip(synth_kind_for({}, std::stoi(plain.clip(i).id)), 99, std::stoi(plain.clip(i).id));
    EXPECT_EQ(phrasing.clip(i).captions, expected.heldout_captions);
    EXPECT_EQ(plain.clip(i).captions, expected.captions);
  }
  o.split = "phrasing";
  EXPECT_THROW(InterHumanDataset::load(o), InvalidArgument);
}

TEST(SynthDatasetDeterminism, SameSeedGivesIdenticalFilesOnAnyThreadCount) {
  const fs::path one = fresh_dir("one"), two = fresh_dir("two");
  SynthOptions o;
  o.clips = 6;
  o.seed = 5;
  o.kinds = {"wave", "kick", "dance"};
  o.threads = 1;
  write_synth_dataset(one.string(), o);
  o.threads = 2;
  write_synth_dataset(two.string(), o);
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(one)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), one);
    EXPECT_EQ(read_file(e.path().string(), hitmm::file_limits::checkpoint), read_file((two / rel).string(), hitmm::file_limits::checkpoint)) << rel;
    ++files;
  }
  // 3 files per clip; train/val/test/test_phrasing.txt, ignore_list, kinds.tsv, contacts.tsv
  // (6 clips leave the test split, and so annots_phrasing/, empty).
  EXPECT_EQ(files, 6u * 3 + 7);
  fs::remove_all(one);
  fs::remove_all(two);
}

}  // namespace
}  // namespace hitmm
