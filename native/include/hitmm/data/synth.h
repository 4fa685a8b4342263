// The procedural two-person interaction generator: captioned clips of 33 kinds on the 22-joint
// skeleton, person1 active (initiates) and person2 passive (reacts), written in InterHuman's
// on-disk layout. Everything is deterministic from (seed, clip index).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/motion/interaction.h"

namespace hitmm {

// The kinds the generator knows, in a fixed order: handshake, hug, wave, high_five, fist_bump,
// bow, push, punch, kick, pull, walk_toward, give, dance, chase, pat_shoulder, point, converse,
// quarrel, comfort, arm_in_arm, side_by_side, pull_elbow, lead_by_hand, waltz, help_up,
// bow_together, salute, pat_a_cake, fight, bump, pass_by, celebrate, tag.
const std::vector<std::string>& synth_kinds();

// Joints of person1 and person2 that the clip means to touch on frames [first, last].
struct SynthContact {
  int joint_a = 0;
  int joint_b = 0;
  int64_t first = 0;
  int64_t last = 0;
};

// The modifiers a clip honours (0: not said). Captions say them; the motion shows them.
struct SynthModifiers {
  int speed = 0;      // -1 slowly (the clip is retimed longer), +1 quickly
  int amplitude = 0;  // -1 small / gently, +1 big / hard
  int emotion = 0;    // 0 none, 1 angrily, 2 happily, 3 shyly
  int repeats = 0;    // times the repeated motion happens (punches, pats, bows, jumps, claps); 0: not counted
  int distance = 0;   // -1 up close from the start, +1 from far away
  double tempo = 1.0; // how much longer (> 1) or shorter the clip was made than its plan
};

struct SynthClip {
  std::string kind;
  Interaction interaction;            // joints [2, T, 22, 3], 60 <= T <= 300, 30 fps
  std::vector<std::string> captions;  // 3 distinct captions in the training phrasing
  // 3 distinct captions from the held-out templates and synonyms (training never sees them).
  std::vector<std::string> heldout_captions;
  SynthModifiers modifiers;
  std::vector<SynthContact> contacts;
  // The side word ("left" / "right") every caption of a lateralised clip contains; "" otherwise.
  std::string side_word;
};

// The words and phrases (lower case) only the held-out captions use: no training caption holds
// one, every held-out caption at least one.
const std::vector<std::string>& synth_heldout_phrases();

// One clip of `kind` whose randomness comes only from (seed, index).
// InvalidArgument naming the kind and listing the allowed ones when it is unknown.
SynthClip synth_clip(const std::string& kind, uint64_t seed, int64_t index);
// The kind of clip `index` when cycling through `kinds` (all kinds when empty).
std::string synth_kind_for(const std::vector<std::string>& kinds, int64_t index);

struct SynthOptions {
  int64_t clips = 1000;             // 1 .. 1,000,000
  uint64_t seed = 0;
  std::vector<std::string> kinds;   // empty: all kinds
  int threads = 2;                  // 1 .. 64
};

struct SynthSummary {
  int64_t clips = 0;
  int64_t frames = 0;
  double seconds = 0;
};

// Writes clips "000000".."N-1" (motions_processed/person{1,2}/<id>.npy, annots/<id>.txt), then
// train.txt / val.txt / test.txt (85/5/10 %, shuffled from the seed), an empty ignore_list.txt,
// kinds.tsv (id<TAB>kind) and contacts.tsv (id<TAB>kind<TAB>joint_a<TAB>joint_b<TAB>first<TAB>last).
// The test clips also get held-out captions, annots_phrasing/<id>.txt, listed in
// test_phrasing.txt: the split "test_phrasing" grades the same clips with words training never saw.
SynthSummary write_synth_dataset(const std::string& root, const SynthOptions& options);

}  // namespace hitmm
