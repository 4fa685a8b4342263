// Captions written the way InterHuman's are: three per clip from varied templates.
#pragma once
#include <string>
#include <vector>

#include "synth_scene.h"

namespace hitmm::synth {

// Three distinct captions; lateralised kinds name the side in every one.
std::vector<std::string> make_captions(const ClipFacts& facts, Rng& rng);
// The side word every caption of these facts contains ("left" / "right"), or "".
std::string side_word(const ClipFacts& facts);

}  // namespace hitmm::synth
