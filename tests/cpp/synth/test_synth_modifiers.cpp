// The modifiers captions ask for and the motion shows, the new kinds' contacts, and the
// held-out phrasing that training never sees.
#include <gtest/gtest.h>

#include <ATen/ATen.h>

#include <cctype>
#include <regex>
#include <set>

#include "hitmm/data/data_stats.h"
#include "hitmm/data/modifier_bench.h"
#include "hitmm/data/synth.h"
#include "hitmm/motion/skeleton.h"
#include "synth_test_support.h"

namespace hitmm {
namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool holds_phrase(const std::string& caption, const std::string& phrase) {
  const std::string text = lower(caption);
  for (size_t at = text.find(phrase); at != std::string::npos; at = text.find(phrase, at + 1)) {
    const bool start = at == 0 || !std::isalpha(static_cast<unsigned char>(text[at - 1]));
    const size_t e = at + phrase.size();
    if (start && (e >= text.size() || !std::isalpha(static_cast<unsigned char>(text[e])))) return true;
  }
  return false;
}

// Clips of every kind beyond the shared samples: indices 5..(5 + n) under the shared seed.
const std::vector<SynthClip>& more_clips() {
  static const std::vector<SynthClip> clips = [] {
    std::vector<SynthClip> out;
    for (const auto& kind : synth_kinds()) {
      for (int i = 0; i < 18; ++i) out.push_back(synth_clip(kind, test::kSynthSeed, test::kClipsPerKind + i));
    }
    return out;
  }();
  return clips;
}

TEST(SynthHeldout, NoHeldoutPhraseInAnyTrainingCaption) {
  size_t checked = 0;
  auto check = [&](const SynthClip& c) {
    for (const auto& caption : c.captions) {
      for (const auto& p : synth_heldout_phrases()) EXPECT_FALSE(holds_phrase(caption, p)) << p << " in: " << caption;
      ++checked;
    }
  };
  for (const auto& [kind, clips] : test::synth_samples()) {
    for (const auto& c : clips) check(c);
  }
  for (const auto& c : more_clips()) check(c);
  EXPECT_GT(checked, 2000u);
}

TEST(SynthHeldout, EveryHeldoutCaptionIsNewPhrasingOfTheSameClip) {
  std::set<std::string> training;
  for (const auto& c : more_clips()) training.insert(c.captions.begin(), c.captions.end());
  for (const auto& c : more_clips()) {
    ASSERT_EQ(c.heldout_captions.size(), 3u) << c.kind;
    EXPECT_EQ(std::set<std::string>(c.heldout_captions.begin(), c.heldout_captions.end()).size(), 3u) << c.kind;
    for (const auto& caption : c.heldout_captions) {
      bool held = false;
      for (const auto& p : synth_heldout_phrases()) held = held || holds_phrase(caption, p);
      EXPECT_TRUE(held) << c.kind << ": " << caption;
      EXPECT_EQ(training.count(caption), 0u) << caption;
      EXPECT_EQ(caption.back(), '.') << caption;
      EXPECT_TRUE(std::isupper(static_cast<unsigned char>(caption.front()))) << caption;
      if (!c.side_word.empty()) {
        EXPECT_TRUE(std::regex_search(caption, std::regex("\\b" + c.side_word + "\\b"))) << c.kind << ": " << caption;
      }
      EXPECT_EQ(caption.find('{'), std::string::npos) << caption;
      EXPECT_EQ(caption.find('['), std::string::npos) << caption;
    }
  }
}

TEST(SynthCaptions, CaptionsSayTheModifiersTheClipHonours) {
  const std::regex slow(R"(\b(slowly|slow pace)\b)"), quick(R"(\b(quickly|fast|in a hurry)\b)");
  const std::regex emotion(R"(\b(angrily|in anger|happily|cheerfully|joyfully|shyly|timidly)\b)");
  const std::regex repeats(R"(\b(twice|three times|four times)\b)");
  int speed = 0, feeling = 0, counted = 0;
  for (const auto& c : more_clips()) {
    const std::string first = lower(c.captions.front());
    const SynthModifiers& m = c.modifiers;
    if (m.emotion != 0) {
      EXPECT_TRUE(std::regex_search(first, emotion)) << c.kind << ": " << first;
      ++feeling;
    } else if (m.speed != 0) {
      EXPECT_TRUE(std::regex_search(first, m.speed < 0 ? slow : quick)) << c.kind << ": " << first;
      EXPECT_EQ(m.speed < 0, m.tempo > 1.0) << c.kind;
      ++speed;
    }
    if (m.repeats >= 2) {
      EXPECT_TRUE(std::regex_search(first, repeats)) << c.kind << ": " << first;
      ++counted;
    }
  }
  EXPECT_GT(speed, 40);
  EXPECT_GT(feeling, 20);
  EXPECT_GT(counted, 20);
}

TEST(SynthModifiers, EveryModifierIsVisibleInTheMotion) {
  std::vector<ModifierClip> clips;
  for (const auto& c : more_clips()) clips.push_back({"", c.kind, c.captions.front(), c.interaction.joints});
  for (const auto& [kind, samples] : test::synth_samples()) {
    for (const auto& c : samples) clips.push_back({"", c.kind, c.captions.front(), c.interaction.joints});
  }
  const auto checks = measure_modifiers(clips);
  ASSERT_GE(checks.size(), 12u);
  for (const auto& c : checks) {
    EXPECT_TRUE(c.pass) << c.modifier << " / " << c.measure << ": score " << c.score << " (" << c.rule << "), "
                        << c.n_a << " vs " << c.n_b << " clips";
  }
}

TEST(SynthKinds, AtLeastThirtyTwoKindsWithTheirRoles) {
  const auto& kinds = synth_kinds();
  EXPECT_GE(kinds.size(), 32u);
  for (const char* k : {"converse", "quarrel", "comfort", "arm_in_arm", "side_by_side", "pull_elbow", "lead_by_hand",
                        "waltz", "help_up", "bow_together", "salute", "pat_a_cake", "fight", "bump", "pass_by",
                        "celebrate", "tag"}) {
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), k), kinds.end()) << k;
  }
}

// Contacts each new touching kind declares, and how close the joints must come (cm): hands meet
// hands closely, a hand on a shoulder rests on its surface; a hand gripping the arm near the
// elbow while both walk, and two shoulder joints in a bump (through both shoulders' flesh), less so.
TEST(SynthContact, NewContactKindsTouchWhereTheyDeclare) {
  const std::map<std::string, double> limit = {
      {"comfort", 10.0}, {"arm_in_arm", 10.0}, {"pull_elbow", 20.0}, {"lead_by_hand", 8.0}, {"waltz", 12.0},
      {"help_up", 8.0},  {"pat_a_cake", 8.0},  {"bump", 25.0},       {"celebrate", 12.0},   {"tag", 14.0}};
  for (const auto& [kind, cm] : limit) {
    for (const SynthClip& c : test::synth_samples().at(kind)) {
      ASSERT_FALSE(c.contacts.empty()) << kind;
      for (const SynthContact& k : c.contacts) {
        EXPECT_GE(k.last, k.first) << kind;
        const auto d = joint_distances_cm(c.interaction.joints, k.joint_a, k.joint_b, k.first, k.last);
        EXPECT_LE(*std::max_element(d.begin(), d.end()), cm) << kind << " joints " << k.joint_a << "-" << k.joint_b;
        // The contact is made during the clip, not held from its first frame.
        const auto start = joint_distances_cm(c.interaction.joints, k.joint_a, k.joint_b, 0, 0);
        EXPECT_GT(start.front(), cm) << kind;
      }
    }
  }
}

TEST(SynthContact, PatACakeMeetsOncePerClapItCounts) {
  for (const SynthClip& c : test::synth_samples().at("pat_a_cake")) {
    EXPECT_GE(c.modifiers.repeats, 2);
    EXPECT_EQ(c.contacts.size(), 2u * c.modifiers.repeats);
  }
}

}  // namespace
}  // namespace hitmm
