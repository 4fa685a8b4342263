#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <ATen/ATen.h>

#include "hitmm/data/augment.h"
#include "hitmm/data/batches.h"
#include "hitmm/data/data_stats.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/interaction.h"
#include "hitmm/motion/npy.h"
#include "../test_errors.h"
#include "../test_support.h"

namespace hitmm {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// A folder with clips 0..5 (lengths 40..90 frames) in train, 6 in val, 7 in test.
std::string make_dataset(const std::string& name) {
  const fs::path root = fs::path(::testing::TempDir()) / name;
  fs::remove_all(root);
  for (int i = 0; i < 8; ++i) {
    auto in = Interaction::from_joints(test::smooth_pair(40 + 10 * i, 100 + i));
    write_interhuman_clip(root.string(), std::to_string(i), in,
                          {"one person raises the left hand", "the first turns clockwise",
                           "two people stand"});
  }
  write_text(root / "train.txt", "0\n1\n2\n3\n4\n5\n\n");
  write_text(root / "val.txt", "6\n");
  write_text(root / "test.txt", "7\n");
  return root.string();
}

TEST(Dataset, ReadsSplitsCaptionsAndLengths) {
  const auto root = make_dataset("ds_splits");
  auto train = InterHumanDataset::load({root, "train"});
  ASSERT_EQ(train.size(), 6u);
  EXPECT_EQ(train.clip(2).n_frames(), 60);
  EXPECT_EQ(train.clip(2).captions.size(), 3u);
  EXPECT_EQ(train.clip(0).joints.sizes(), (at::IntArrayRef{2, 40, 22, 3}));
  EXPECT_EQ(InterHumanDataset::load({root, "all"}).size(), 8u);
  EXPECT_EQ(InterHumanDataset::load({root, "test"}).clip(0).id, "7");
  EXPECT_THROW(InterHumanDataset::load({root, "dev"}), InvalidArgument);
}

TEST(Dataset, IgnoreListRemovesClips) {
  const auto root = make_dataset("ds_ignore");
  write_text(fs::path(root) / "ignore_list.txt", "1\n3\n");
  auto train = InterHumanDataset::load({root, "train"});
  EXPECT_EQ(train.size(), 4u);
  for (const auto& c : train.clips()) EXPECT_TRUE(c.id != "1" && c.id != "3");
}

TEST(Dataset, BadClipsNameTheClipOrAreSkipped) {
  const auto root = make_dataset("ds_bad");
  const fs::path r(root);
  fs::remove(r / "motions_processed/person2/1.npy");                           // missing file
  write_interhuman_clip(root, "2", Interaction::from_joints(test::smooth_pair(10, 5)), {"short"});
  write_text(r / "annots/3.txt", "\n  \n");                                   // no captions
  write_npy((r / "motions_processed/person1/4.npy").string(), at::zeros({50, 100}));  // wrong shape
  const std::pair<std::string, std::string> expected[] = {
      {"1", "person2/1.npy"}, {"2", "too short"}, {"3", "no captions"}, {"4", "312"}};
  for (const auto& [id, what] : expected) {
    write_text(r / "train.txt", id + "\n");
    try {
      InterHumanDataset::load({root, "train"});
      FAIL() << "clip " << id << " was accepted";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("clip " + id), std::string::npos) << m;
      EXPECT_NE(m.find(what), std::string::npos) << m;
    }
  }
  write_text(r / "train.txt", "0\n1\n2\n3\n4\n5\n");
  DatasetOptions skip{root, "train"};
  skip.skip_bad = true;
  auto data = InterHumanDataset::load(skip);
  EXPECT_EQ(data.size(), 2u);
  EXPECT_EQ(data.problems().size(), 4u);
}

void poison_with_nan(const fs::path& root, const std::string& id) {
  const auto path = (root / "motions_processed/person1" / (id + ".npy")).string();
  at::Tensor raw = read_npy(path).clone();
  raw[3][7] = NAN;
  write_npy(path, raw);
}

TEST(Dataset, ANanClipIsSkippedAndNamedWithItsReason) {
  const auto root = make_dataset("ds_nan");
  poison_with_nan(root, "2");
  std::ostringstream warnings;
  DatasetOptions skip{root, "train"};
  skip.skip_bad = true;
  skip.warnings = &warnings;
  const auto data = InterHumanDataset::load(skip);
  EXPECT_EQ(data.size(), 5u);
  const std::string said = warnings.str();
  EXPECT_NE(said.find("warning: " + root + ": skipped clip 2: "), std::string::npos) << said;
  EXPECT_NE(said.find("person1/2.npy"), std::string::npos) << said;
  EXPECT_NE(said.find("finite"), std::string::npos) << said;
}

TEST(Dataset, AFolderOfOnlyBadClipsNamesTheFirstReason) {
  const auto root = make_dataset("ds_all_bad");
  for (const char* id : {"6"}) poison_with_nan(root, id);
  DatasetOptions skip{root, "val"};
  skip.skip_bad = true;
  try {
    InterHumanDataset::load(skip);
    FAIL() << "a split of only NaN clips was accepted";
  } catch (const FormatError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no usable clips"), std::string::npos) << m;
    EXPECT_NE(m.find("clip 6"), std::string::npos) << m;
    EXPECT_NE(m.find("person1/6.npy"), std::string::npos) << m;
  }
}

TEST(DataStats, NanPositionsFailTheCheckNamingTheClip) {
  const auto root = make_dataset("ds_stats_nan");
  const auto clean = compute_data_stats(root, 1);
  EXPECT_TRUE(clean.nonfinite_clips.empty());
  poison_with_nan(root, "4");
  const auto s = compute_data_stats(root, 1);
  EXPECT_EQ(s.nonfinite_clips, std::vector<std::string>{"4"});
  EXPECT_EQ(s.clips, clean.clips - 1);
  EXPECT_TRUE(std::isfinite(s.slide_mean_cm) && std::isfinite(s.penetration_max_cm));
  const auto checks = check_data_stats(s);
  bool failed = false;
  for (const auto& c : checks) failed = failed || (!c.pass && c.name.find("NaN") != std::string::npos);
  EXPECT_TRUE(failed);
  EXPECT_NE(format_data_stats(s, checks).find("infinity (1): 4"), std::string::npos);
}

TEST(Dataset, NormaliserComesFromTheTrainingSplit) {
  const auto root = make_dataset("ds_norm");
  auto train = InterHumanDataset::load({root, "train"});
  auto n = train.fit_normalizer();
  ASSERT_EQ(n.dims(), n_feature_dims);
  std::vector<at::Tensor> all;
  for (const auto& c : train.clips()) {
    auto p = encode_pair(c.joints, c.rotations);
    all.push_back(p.person1);
    all.push_back(p.person2);
  }
  auto direct = Normalizer::fit(at::cat(all));
  EXPECT_LT((direct.mean() - n.mean()).abs().max().item<double>(), 1e-4);
  EXPECT_LT((direct.std() - n.std()).abs().max().item<double>(), 1e-3);
}

TEST(Augment, MirrorCaptionSwapsWords) {
  EXPECT_EQ(mirror_caption("The first raises the Left hand, then turns clockwise."),
            "The first raises the Right hand, then turns counterclockwise.");
  EXPECT_EQ(mirror_caption("right-handed; counter-clockwise; leftover"),
            "left-handed; clockwise; leftover");
  EXPECT_EQ(mirror_caption("a counter-attack"), "a counter-attack");
}

TEST(Augment, TheMirrorPolicyMirrorsOnlyClipsWhoseCaptionsNameASide) {
  const std::vector<std::string> unsided{"two people shake hands", "they greet each other"};
  const std::vector<std::string> sided{"two people shake hands", "they shake with the left hand"};
  EXPECT_FALSE(mirrors_clip(MirrorPolicy::sided, unsided));
  EXPECT_TRUE(mirrors_clip(MirrorPolicy::sided, sided));
  EXPECT_TRUE(mirrors_clip(MirrorPolicy::all, unsided));
  EXPECT_FALSE(mirrors_clip(MirrorPolicy::none, sided));
  for (const char* name : {"all", "sided", "none"}) EXPECT_STREQ(mirror_policy_name(parse_mirror_policy(name)), name);
  test::expect_error<InvalidArgument>([] { parse_mirror_policy("some"); }, {"mirror", "all, sided, none"});
}

TEST(Augment, MirrorAndSwapAreExact) {
  auto clip_joints = test::smooth_pair(30, 9);
  auto in = Interaction::from_joints(clip_joints);
  ClipData clip{"x", in.joints, in.rotations, {"the left one waves"}};
  AugmentOptions always;
  always.mirror_probability = 1.0;
  always.swap_probability = 1.0;
  std::mt19937_64 rng(1);
  auto s = make_pair_sample(clip, rng, always);
  EXPECT_TRUE(s.mirrored && s.swapped);
  EXPECT_EQ(s.caption, "the right one waves");
  // The first person of the sample is the mirrored second person of the clip, in its own frame.
  auto expected = mirror_joints(in.joints).flip(0);
  auto pair = encode_pair(expected, mirror_rotations(in.rotations).flip(0));
  EXPECT_LT((s.features[0] - pair.person1).abs().max().item<double>(), 1e-5);
  EXPECT_LT((mirror_joints(mirror_joints(in.joints)) - in.joints).abs().max().item<double>(), 1e-7);
  EXPECT_LT((mirror_rotations(mirror_rotations(in.rotations)) - in.rotations).abs().max().item<double>(),
            1e-7);
}

TEST(Augment, CropsLongClips) {
  auto in = Interaction::from_joints(test::smooth_pair(80, 4));
  ClipData clip{"x", in.joints, in.rotations, {"c"}};
  AugmentOptions crop;
  crop.max_frames = 50;
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20; ++i) {
    auto s = make_pair_sample(clip, rng, crop);
    EXPECT_EQ(s.features.size(1), 49);
    EXPECT_GE(s.start, 0);
    EXPECT_LE(s.start, 30);
  }
}

TEST(Batches, PairBatchesArePaddedWithLengths) {
  const auto root = make_dataset("ds_batches");
  auto train = InterHumanDataset::load({root, "train"});
  auto n = train.fit_normalizer();
  BatchOptions o;
  o.batch_size = 4;
  o.seed = 7;
  auto b = make_pair_batch(train, n, o, 0);
  ASSERT_EQ(b.features.size(0), 4);
  ASSERT_EQ(b.features.size(1), 2);
  ASSERT_EQ(b.features.size(3), n_feature_dims);
  EXPECT_EQ(b.features.size(2), b.lengths.max().item<int64_t>());
  EXPECT_EQ(b.captions.size(), 4u);
  for (int64_t i = 0; i < 4; ++i) {
    const int64_t len = b.lengths[i].item<int64_t>();
    EXPECT_GE(len, 39);
    EXPECT_TRUE(b.features[i].slice(1, len).eq(0).all().item<bool>()) << "padding is not zero";
    EXPECT_GT(b.features[i].slice(1, 0, len).abs().sum().item<double>(), 0.0);
  }
  // The same seed and index give the same batch; another index a different one.
  EXPECT_TRUE(at::equal(make_pair_batch(train, n, o, 0).features, b.features));
  EXPECT_FALSE(at::equal(make_pair_batch(train, n, o, 1).features.slice(2, 0, 39),
                         b.features.slice(2, 0, 39)));
}

TEST(Batches, EveryClipOnceAnEpoch) {
  const auto root = make_dataset("ds_epoch");
  auto train = InterHumanDataset::load({root, "train"});
  auto n = train.fit_normalizer();
  BatchOptions o;
  o.batch_size = 3;
  std::multiset<int64_t> lengths;
  for (int k = 0; k < 2; ++k) {
    auto b = make_pair_batch(train, n, o, k);
    for (int64_t i = 0; i < 3; ++i) lengths.insert(b.lengths[i].item<int64_t>());
  }
  EXPECT_EQ(lengths, (std::multiset<int64_t>{39, 49, 59, 69, 79, 89}));
}

TEST(Batches, WindowsAndPrefetchKeepTheOrder) {
  const auto root = make_dataset("ds_windows");
  auto train = InterHumanDataset::load({root, "train"});
  auto n = train.fit_normalizer();
  BatchOptions o;
  o.batch_size = 5;
  o.window = 64;
  auto w = make_window_batch(train, n, o, 2);
  EXPECT_EQ(w.windows.sizes(), (at::IntArrayRef{5, 64, n_feature_dims}));
  Prefetcher<WindowBatch> fetch([&](int64_t k) { return make_window_batch(train, n, o, k); }, 0, 2);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(at::equal(fetch.next().windows, make_window_batch(train, n, o, k).windows)) << k;
  }
  BatchOptions too_long = o;
  too_long.window = 200;
  EXPECT_THROW(make_window_batch(train, n, too_long, 0), InvalidArgument);
  Prefetcher<WindowBatch> failing([&](int64_t k) { return make_window_batch(train, n, too_long, k); }, 0);
  EXPECT_THROW(failing.next(), InvalidArgument);
}

}  // namespace
}  // namespace hitmm
