#include "hitmm/data/augment.h"

#include <cctype>

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm {

namespace {

at::Tensor mirror_index() {
  return at::tensor(std::vector<int64_t>(joint_mirror.begin(), joint_mirror.end()), at::kLong);
}

std::string mirrored_word(const std::string& word) {
  std::string lower = word;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::pair<const char*, const char*> pairs[] = {
      {"left", "right"},         {"right", "left"},
      {"clockwise", "counterclockwise"}, {"counterclockwise", "clockwise"},
      {"anticlockwise", "clockwise"},    {"leftward", "rightward"},
      {"rightward", "leftward"},         {"leftwards", "rightwards"},
      {"rightwards", "leftwards"}};
  for (auto [from, to] : pairs) {
    if (lower == from) {
      std::string out = to;
      if (std::isupper(static_cast<unsigned char>(word[0]))) out[0] = static_cast<char>(std::toupper(out[0]));
      return out;
    }
  }
  return word;
}

}  // namespace

at::Tensor mirror_joints(const at::Tensor& joints) {
  return joints.index_select(-2, mirror_index()) * at::tensor({-1.0f, 1.0f, 1.0f}, joints.options());
}

at::Tensor mirror_rotations(const at::Tensor& rotations) {
  // M R M for M = diag(-1, 1, 1) is the quaternion (w, x, -y, -z).
  return rotations.index_select(-2, mirror_index()) *
         at::tensor({1.0f, 1.0f, -1.0f, -1.0f}, rotations.options());
}

std::string mirror_caption(const std::string& caption) {
  std::string out, word;
  auto flush = [&] {
    out += mirrored_word(word);
    word.clear();
  };
  for (size_t i = 0; i < caption.size(); ++i) {
    const char c = caption[i];
    // "counter-clockwise" and "anti-clockwise" are read as one word.
    const bool joins = c == '-' && caption.compare(i + 1, 9, "clockwise") == 0 &&
                       (word == "counter" || word == "Counter" || word == "anti" || word == "Anti");
    if (std::isalpha(static_cast<unsigned char>(c))) {
      word += c;
    } else if (joins) {
      continue;
    } else {
      flush();
      out += c;
    }
  }
  flush();
  return out;
}

PairSample make_pair_sample(const ClipData& clip, std::mt19937_64& rng, const AugmentOptions& options) {
  if (options.max_frames < 2) throw InvalidArgument("max_frames must be >= 2");
  const int64_t T = clip.n_frames();
  const int64_t L = std::min(T, options.max_frames);
  PairSample s;
  s.start = std::uniform_int_distribution<int64_t>(0, T - L)(rng);
  auto joints = clip.joints.slice(1, s.start, s.start + L);        // [2, L, 22, 3]
  auto rotations = clip.rotations.slice(1, s.start, s.start + L);  // [2, L, 22, 4]
  s.mirrored = std::bernoulli_distribution(options.mirror_probability)(rng) && mirrors_clip(options.mirror, clip.captions);
  s.swapped = std::bernoulli_distribution(options.swap_probability)(rng);
  const size_t pick = std::uniform_int_distribution<size_t>(0, clip.captions.size() - 1)(rng);
  s.caption = clip.captions[pick];
  if (s.mirrored) {
    joints = mirror_joints(joints);
    rotations = mirror_rotations(rotations);
    s.caption = mirror_caption(s.caption);
  }
  if (s.swapped) {
    joints = joints.flip(0);
    rotations = rotations.flip(0);
  }
  auto pair = encode_pair(joints, rotations);
  s.features = at::stack({pair.person1, pair.person2});  // [2, L-1, 262]
  return s;
}

MirrorPolicy parse_mirror_policy(const std::string& text) {
  if (text == "all") return MirrorPolicy::all;
  if (text == "sided") return MirrorPolicy::sided;
  if (text == "none") return MirrorPolicy::none;
  throw InvalidArgument("mirror = \"" + text + "\": allowed are all, sided, none");
}

const char* mirror_policy_name(MirrorPolicy policy) {
  return policy == MirrorPolicy::all ? "all" : policy == MirrorPolicy::sided ? "sided" : "none";
}

bool mirrors_clip(MirrorPolicy policy, const std::vector<std::string>& captions) {
  if (policy != MirrorPolicy::sided) return policy == MirrorPolicy::all;
  for (const auto& c : captions)
    if (mirror_caption(c) != c) return true;
  return false;
}

}  // namespace hitmm
