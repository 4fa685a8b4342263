// The kind registry and one clip from (kind, seed, index).
#include "hitmm/data/synth.h"

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "synth_captions.h"
#include "synth_kinds.h"

namespace hitmm {

namespace {

using KindFn = void (*)(synth::Scene&);

// Which manner modifiers a kind honours (a user would ask for them and the motion shows them).
constexpr unsigned kSpeed = 1, kAmp = 2, kAngry = 4, kHappy = 8, kShy = 16;

struct KindEntry {
  const char* name;
  KindFn fn;
  unsigned manners;
};

const std::vector<KindEntry>& kind_table() {
  using namespace synth;
  static const std::vector<KindEntry> table = {
      {"handshake", kind_handshake, kSpeed | kAmp | kHappy | kShy},
      {"hug", kind_hug, kSpeed | kHappy | kShy},
      {"wave", kind_wave, kSpeed | kAmp | kHappy | kShy},
      {"high_five", kind_high_five, kSpeed | kHappy},
      {"fist_bump", kind_fist_bump, kSpeed | kHappy},
      {"bow", kind_bow, kSpeed | kAmp | kShy},
      {"push", kind_push, kSpeed | kAmp | kAngry},
      {"punch", kind_punch, kSpeed | kAmp | kAngry},
      {"kick", kind_kick, kSpeed | kAmp | kAngry},
      {"pull", kind_pull, kSpeed | kAngry},
      {"walk_toward", kind_walk_toward, kSpeed | kHappy | kShy},
      {"give", kind_give, kSpeed | kHappy | kShy},
      {"dance", kind_dance, kSpeed | kHappy},
      {"chase", kind_chase, 0},
      {"pat_shoulder", kind_pat_shoulder, kSpeed | kAmp},
      {"point", kind_point, kSpeed},
      {"converse", kind_converse, kSpeed | kAmp | kHappy | kAngry},
      {"quarrel", kind_quarrel, kSpeed | kAmp},
      {"comfort", kind_comfort, kSpeed},
      {"arm_in_arm", kind_arm_in_arm, kSpeed | kHappy},
      {"side_by_side", kind_side_by_side, kSpeed | kHappy | kShy},
      {"pull_elbow", kind_pull_elbow, kSpeed | kAngry},
      {"lead_by_hand", kind_lead_by_hand, kSpeed | kHappy},
      {"waltz", kind_waltz, kSpeed | kHappy},
      {"help_up", kind_help_up, kSpeed},
      {"bow_together", kind_bow_together, kSpeed | kAmp},
      {"salute", kind_salute, kSpeed},
      {"pat_a_cake", kind_pat_a_cake, kSpeed | kHappy},
      {"fight", kind_fight, kSpeed | kAngry},
      {"bump", kind_bump, kSpeed},
      {"pass_by", kind_pass_by, kSpeed | kHappy | kShy},
      {"celebrate", kind_celebrate, kSpeed | kAmp},
      {"tag", kind_tag, kHappy},
  };
  return table;
}

// Draws at most one manner modifier the kind honours and sets the tempo it implies.
void choose_manner(synth::Scene& s, unsigned manners) {
  synth::Rng& r = s.rng;
  std::vector<int> options;  // 0 slow, 1 quick, 2 small, 3 big, 4 + emotion
  if (manners & kSpeed) options.insert(options.end(), {0, 1});
  if (manners & kAmp) options.insert(options.end(), {2, 3});
  if (manners & kAngry) options.push_back(4 + synth::kAngry);
  if (manners & kHappy) options.push_back(4 + synth::kHappy);
  if (manners & kShy) options.push_back(4 + synth::kShy);
  if (options.empty() || !synth::chance(r, 0.5)) return;
  const int m = synth::pick(r, options);
  auto& f = s.facts;
  if (m == 0) f.speed = -1;
  if (m == 1) f.speed = 1;
  if (m == 2) f.amplitude = -1;
  if (m == 3) f.amplitude = 1;
  if (m >= 4) f.emotion = m - 4;
  if (f.speed < 0) s.tempo = synth::uniform(r, 1.45, 1.75);
  if (f.speed > 0) s.tempo = synth::uniform(r, 0.6, 0.72);
  if (f.emotion == synth::kAngry) {
    f.amplitude = 1;
    s.tempo = synth::uniform(r, 0.75, 0.85);
  } else if (f.emotion == synth::kHappy) {
    f.amplitude = 1;
    s.tempo = synth::uniform(r, 0.85, 0.95);
  } else if (f.emotion == synth::kShy) {
    f.amplitude = -1;
    s.tempo = synth::uniform(r, 1.25, 1.4);
  }
}

// The active person's posture for an emotion: leaning in (angry), head up and a bounce (happy),
// head down and a slight stoop (shy).
void emotion_posture(synth::Scene& s) {
  synth::Person& a = s.a;
  switch (s.facts.emotion) {
    case synth::kAngry:
      a.lean = synth::uniform(s.rng, 0.08, 0.14);
      a.head_down = -0.05;
      break;
    case synth::kHappy:
      a.head_down = -synth::uniform(s.rng, 0.06, 0.12);
      a.crouch.oscillate(0, s.end, synth::uniform(s.rng, 0.012, 0.02), synth::uniform(s.rng, 1.6, 2.2), 0, 10);
      break;
    case synth::kShy:
      a.lean = synth::uniform(s.rng, 0.05, 0.1);
      a.head_down = synth::uniform(s.rng, 0.25, 0.4);
      break;
    default:
      break;
  }
}

std::string allowed_kinds() {
  std::string out;
  for (const auto& k : synth_kinds()) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace

const std::vector<std::string>& synth_kinds() {
  static const std::vector<std::string> kinds = [] {
    std::vector<std::string> out;
    for (const auto& k : kind_table()) out.push_back(k.name);
    return out;
  }();
  return kinds;
}

const std::vector<std::string>& synth_heldout_phrases() { return synth::heldout_phrases(); }

std::string synth_kind_for(const std::vector<std::string>& kinds, int64_t index) {
  const auto& list = kinds.empty() ? synth_kinds() : kinds;
  if (index < 0) throw InvalidArgument("clip index=" + std::to_string(index) + " is not allowed: it must be >= 0");
  return list[static_cast<size_t>(index % static_cast<int64_t>(list.size()))];
}

SynthClip synth_clip(const std::string& kind, uint64_t seed, int64_t index) {
  const KindEntry* entry = nullptr;
  for (const auto& k : kind_table()) {
    if (k.name == kind) entry = &k;
  }
  if (!entry) throw InvalidArgument("kind '" + kind + "' is not known: use one of " + allowed_kinds());
  if (index < 0) throw InvalidArgument("clip index=" + std::to_string(index) + " is not allowed: it must be >= 0");
  synth::Rng rng = synth::clip_rng(seed, index);
  synth::Scene scene(rng);
  scene.facts.kind = kind;
  choose_manner(scene, entry->manners);
  entry->fn(scene);
  emotion_posture(scene);
  at::Tensor joints = scene.finish();  // [2, T, 22, 3]
  SynthClip clip;
  clip.kind = kind;
  clip.captions = synth::make_captions(scene.facts, rng);
  clip.heldout_captions = synth::make_heldout_captions(scene.facts, rng);
  clip.modifiers = {scene.facts.speed, scene.facts.amplitude, scene.facts.emotion, scene.facts.repeats,
                    scene.facts.distance, scene.tempo};
  clip.side_word = synth::side_word(scene.facts);
  clip.interaction = Interaction::from_joints(joints, clip.captions.front(), static_cast<int64_t>(seed));
  for (const synth::Contact& c : scene.contacts) clip.contacts.push_back({c.joint_a, c.joint_b, c.first, c.last});
  return clip;
}

}  // namespace hitmm
