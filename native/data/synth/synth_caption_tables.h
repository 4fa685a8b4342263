// The caption templates of every kind, for training and for the held-out phrasing test.
//
// A template is a sentence with choices and slots, rendered by synth_captions.cpp:
//   [a|b|c]   one of the alternatives (an empty one leaves nothing)
//   {A} {B}   first mention of the active / passive person ("a man" ... "a woman"); {Bs} the
//             passive one's first mention as a subject ("she" where {B} is "her")
//   {A2} {B2} later subject ("he" / "she"), {Ao} {Bo} later object, {Ap} {Bp} possessive
//   {AB}      both as a plural subject ("two friends", "they")
//   {PB} {PA} the passive voice: the passive person as subject, the active one after "by"
//   {hand} {ohand} {leg}  the side words of the active hand, the passive hand, the kicking leg
//   {dir}     "clockwise" / "counterclockwise";  {pdir} "left" / "right" (where a person points)
//   {how}     the manner the clip honours (" slowly", " angrily", " hard"), or nothing
//   {times}   how many times the repeated motion happens (" twice"), or nothing
//   {dist}    " from far away" / " up close" when the clip shows it, or nothing
// Training and held-out templates use disjoint words (heldout_phrases() lists the held-out ones).
#pragma once
#include <string>
#include <vector>

#include "synth_scene.h"

namespace hitmm::synth {

struct CaptionSet {
  std::vector<std::string> train, heldout;
  // How this kind says big / small (training, then held-out); empty when it does not vary it.
  std::vector<std::string> big, small, big_heldout, small_heldout;
};

// Each returns true and fills `out` when the facts' kind is one of its family.
bool greeting_captions(const ClipFacts& f, CaptionSet& out);
bool rough_captions(const ClipFacts& f, CaptionSet& out);
bool social_captions(const ClipFacts& f, CaptionSet& out);
bool together_captions(const ClipFacts& f, CaptionSet& out);

}  // namespace hitmm::synth
