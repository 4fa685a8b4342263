// Clips of every kind: determinism, validity, lengths, skeleton, captions, arguments.
#include <gtest/gtest.h>

#include <ATen/ATen.h>

#include <regex>
#include <set>

#include "hitmm/data/synth.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/skeleton.h"
#include "synth_test_support.h"

namespace hitmm {
namespace {

TEST(SynthDeterminism, SameSeedSameClip) {
  for (const char* kind : {"handshake", "chase", "kick"}) {
    const SynthClip a = synth_clip(kind, 11, 4), b = synth_clip(kind, 11, 4);
    EXPECT_TRUE(at::equal(a.interaction.joints, b.interaction.joints)) << kind;
    EXPECT_EQ(a.captions, b.captions) << kind;
  }
}

TEST(SynthDeterminism, DifferentSeedsAndIndicesDiffer) {
  const SynthClip a = synth_clip("hug", 11, 4), b = synth_clip("hug", 12, 4), c = synth_clip("hug", 11, 5);
  for (const SynthClip* other : {&b, &c}) {
    if (a.interaction.n_frames() == other->interaction.n_frames()) {
      EXPECT_FALSE(at::allclose(a.interaction.joints, other->interaction.joints));
    }
  }
}

TEST(SynthKinds, TheFirstSixteenKindsStay) {
  const auto& kinds = synth_kinds();
  EXPECT_GE(kinds.size(), 32u);
  for (const char* k : {"handshake", "hug", "wave", "high_five", "fist_bump", "bow", "push", "punch", "kick", "pull",
                        "walk_toward", "give", "dance", "chase", "pat_shoulder", "point"}) {
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), k), kinds.end()) << k;
  }
  EXPECT_EQ(synth_kind_for({}, static_cast<int64_t>(kinds.size()) + 1), kinds[1]);
  EXPECT_EQ(synth_kind_for({"bow", "hug"}, 3), "hug");
}

TEST(SynthKinds, EveryKindGivesAValidInteractionOfTwoToTenSeconds) {
  for (const auto& [kind, clips] : test::synth_samples()) {
    for (const SynthClip& c : clips) {
      EXPECT_NO_THROW(c.interaction.validate()) << kind;
      const int64_t T = c.interaction.n_frames();
      EXPECT_GE(T, 60) << kind;
      EXPECT_LE(T, 300) << kind;
      EXPECT_EQ(c.interaction.fps, 30.0);
      EXPECT_EQ(c.kind, kind);
    }
  }
}

TEST(SynthBody, BoneLengthsConstantAndWithinSizeRange) {
  const at::Tensor rest = bone_lengths(default_offsets());  // [22]
  for (const auto& [kind, clips] : test::synth_samples()) {
    for (const SynthClip& c : clips) {
      for (int p = 0; p < 2; ++p) {
        const at::Tensor pos = c.interaction.joints[p].to(at::kDouble);  // [T, 22, 3]
        for (int j = 1; j < n_joints; ++j) {
          const at::Tensor len = (pos.select(1, j) - pos.select(1, joint_parents[j])).norm(2, {-1});  // [T]
          const double lo = len.min().item<double>(), hi = len.max().item<double>();
          const double ref = rest[j].item<double>();
          EXPECT_LT(hi - lo, 2e-4) << kind << " person " << p << " bone " << joint_names[j];
          EXPECT_GE(lo / ref, 0.85) << kind << " bone " << joint_names[j];
          EXPECT_LE(hi / ref, 1.15) << kind << " bone " << joint_names[j];
        }
      }
    }
  }
}

TEST(SynthCaptions, ThreeDistinctCaptionsNamingTheSide) {
  std::set<std::string> all;
  for (const auto& [kind, clips] : test::synth_samples()) {
    for (const SynthClip& c : clips) {
      ASSERT_EQ(c.captions.size(), 3u) << kind;
      EXPECT_EQ(std::set<std::string>(c.captions.begin(), c.captions.end()).size(), 3u) << kind;
      for (const auto& caption : c.captions) {
        all.insert(caption);
        EXPECT_FALSE(caption.empty());
        EXPECT_TRUE(std::isupper(static_cast<unsigned char>(caption.front()))) << caption;
        EXPECT_EQ(caption.back(), '.') << caption;
        if (!c.side_word.empty()) {
          EXPECT_TRUE(std::regex_search(caption, std::regex("\\b" + c.side_word + "\\b"))) << kind << ": " << caption;
        }
      }
    }
  }
  const std::set<std::string> lateral{"wave", "high_five", "fist_bump", "punch", "kick", "pull", "give",
                                      "pat_shoulder", "point", "pull_elbow", "help_up", "fight", "tag"};
  for (const auto& kind : lateral) {
    for (const SynthClip& c : test::synth_samples().at(kind)) EXPECT_FALSE(c.side_word.empty()) << kind;
  }
  EXPECT_GT(all.size(), 300u);
}

TEST(SynthCaptions, KickNamesTheKickingLeg) {
  std::set<std::string> legs;
  for (int i = 0; i < 8; ++i) {
    const SynthClip c = synth_clip("kick", 5, i);
    legs.insert(c.side_word);
    for (const auto& caption : c.captions) EXPECT_NE(caption.find(c.side_word + " "), std::string::npos) << caption;
  }
  EXPECT_EQ(legs, (std::set<std::string>{"left", "right"}));
}

TEST(SynthArguments, BadArgumentsNameTheArgument) {
  try {
    synth_clip("tango", 1, 0);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("tango"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("handshake"), std::string::npos);
  }
  EXPECT_THROW(synth_clip("hug", 1, -1), InvalidArgument);
  SynthOptions o;
  o.clips = 0;
  EXPECT_THROW(write_synth_dataset("/tmp/hitmm_synth_never", o), InvalidArgument);
  o.clips = 2;
  o.kinds = {"hug", "nope"};
  EXPECT_THROW(write_synth_dataset("/tmp/hitmm_synth_never", o), InvalidArgument);
}

}  // namespace
}  // namespace hitmm
