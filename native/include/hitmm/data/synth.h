// The procedural two-person interaction generator: captioned clips of 16 kinds on the 22-joint
// skeleton, person1 active (initiates) and person2 passive (reacts), written in InterHuman's
// on-disk layout. Everything is deterministic from (seed, clip index).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/motion/interaction.h"

namespace hitmm {

// The kinds the generator knows, in a fixed order: handshake, hug, wave, high_five, fist_bump,
// bow, push, punch, kick, pull, walk_toward, give, dance, chase, pat_shoulder, point.
const std::vector<std::string>& synth_kinds();

// Joints of person1 and person2 that the clip means to touch on frames [first, last].
struct SynthContact {
  int joint_a = 0;
  int joint_b = 0;
  int64_t first = 0;
  int64_t last = 0;
};

struct SynthClip {
  std::string kind;
  Interaction interaction;            // joints [2, T, 22, 3], 60 <= T <= 300, 30 fps
  std::vector<std::string> captions;  // 3 distinct captions
  std::vector<SynthContact> contacts;
  // The side word ("left" / "right") every caption of a lateralised clip contains; "" otherwise.
  std::string side_word;
};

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
SynthSummary write_synth_dataset(const std::string& root, const SynthOptions& options);

}  // namespace hitmm
