// Training samples from clips: random crop, mirror (with the caption's left/right words swapped),
// random person swap, then the 262-d features of both persons in the first person's frame.
#pragma once
#include <random>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

#include "hitmm/data/interhuman_dataset.h"

namespace hitmm {

// Which clips training also sees mirrored. A caption that names no side keeps
// its words when mirrored, so mirroring a clip of a handed action ("two people shake hands", right
// hands) would teach that the text means either hand: `sided` mirrors only clips one of whose
// captions names a side (the swap keeps them true), `all` every clip, `none` no clip.
enum class MirrorPolicy { all, sided, none };
// "all" | "sided" | "none" (InvalidArgument naming "mirror" otherwise).
MirrorPolicy parse_mirror_policy(const std::string& text);
const char* mirror_policy_name(MirrorPolicy policy);
// Whether a clip with these captions is mirrored under `policy`.
bool mirrors_clip(MirrorPolicy policy, const std::vector<std::string>& captions);

struct AugmentOptions {
  int64_t max_frames = 300;   // longer clips are cropped at a random start to this many frames
  double swap_probability = 0.5;
  double mirror_probability = 0.5;
  MirrorPolicy mirror = MirrorPolicy::all;  // clips the policy leaves unmirrored never are
};

struct PairSample {
  at::Tensor features;   // [2, L - 1, 262] unnormalised; [0] is the first (active) person
  std::string caption;
  bool swapped = false;
  bool mirrored = false;
  int64_t start = 0;     // first frame of the crop in the clip
};

PairSample make_pair_sample(const ClipData& clip, std::mt19937_64& rng, const AugmentOptions& options);

// Mirror a two-person motion left/right: negate x, swap left/right joints, mirror the local
// rotations (M R M, M = diag(-1, 1, 1)). joints [..., 22, 3], rotations [..., 22, 4].
at::Tensor mirror_joints(const at::Tensor& joints);
at::Tensor mirror_rotations(const at::Tensor& rotations);
// Swaps "left"/"right", "clockwise"/"counterclockwise" (and their capitalised forms) word by word.
std::string mirror_caption(const std::string& caption);

}  // namespace hitmm
