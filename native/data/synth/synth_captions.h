// Captions written the way users write them: many subjects (two people, a man and a woman, two
// friends, he / she ...), verbs and synonyms, word orders, the passive voice, with and without the
// reaction, and every modifier the clip honours (speed, amplitude, emotion, repetitions, distance,
// the side of the hand or leg). Two disjoint phrasings: the training one, and a held-out one
// whose templates, subjects and synonyms training never sees (for the test_phrasing split).
#pragma once
#include <string>
#include <vector>

#include "synth_scene.h"

namespace hitmm::synth {

// Three distinct captions in the training phrasing; lateralised kinds name the side in every one.
std::vector<std::string> make_captions(const ClipFacts& facts, Rng& rng);
// Three distinct captions in the held-out phrasing, with the same guarantees.
std::vector<std::string> make_heldout_captions(const ClipFacts& facts, Rng& rng);
// The side word every caption of these facts contains ("left" / "right"), or "".
std::string side_word(const ClipFacts& facts);
// The words and phrases only the held-out phrasing uses (lower case); every held-out caption
// holds at least one, no training caption any.
const std::vector<std::string>& heldout_phrases();
// The manner a caption of `kind` asks for, from the words of either phrasing: speed (-1 / +1),
// amplitude (-1 / +1, in the kind's own words), emotion (kAngry, kHappy, kShy), repetitions (1-4).
struct MannerSaid {
  int speed = 0, amplitude = 0, emotion = 0, repeats = 0, distance = 0;
};
MannerSaid manner_said(const std::string& kind, const std::string& caption);

}  // namespace hitmm::synth
