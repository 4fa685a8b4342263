// The kind registry and one clip from (kind, seed, index).
#include "hitmm/data/synth.h"

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "synth_captions.h"
#include "synth_kinds.h"

namespace hitmm {

namespace {

using KindFn = void (*)(synth::Scene&);

const std::vector<std::pair<std::string, KindFn>>& kind_table() {
  static const std::vector<std::pair<std::string, KindFn>> table = {
      {"handshake", synth::kind_handshake}, {"hug", synth::kind_hug},
      {"wave", synth::kind_wave},           {"high_five", synth::kind_high_five},
      {"fist_bump", synth::kind_fist_bump}, {"bow", synth::kind_bow},
      {"push", synth::kind_push},           {"punch", synth::kind_punch},
      {"kick", synth::kind_kick},           {"pull", synth::kind_pull},
      {"walk_toward", synth::kind_walk_toward}, {"give", synth::kind_give},
      {"dance", synth::kind_dance},         {"chase", synth::kind_chase},
      {"pat_shoulder", synth::kind_pat_shoulder}, {"point", synth::kind_point},
  };
  return table;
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
    for (const auto& k : kind_table()) out.push_back(k.first);
    return out;
  }();
  return kinds;
}

std::string synth_kind_for(const std::vector<std::string>& kinds, int64_t index) {
  const auto& list = kinds.empty() ? synth_kinds() : kinds;
  if (index < 0) throw InvalidArgument("clip index=" + std::to_string(index) + " is not allowed: it must be >= 0");
  return list[static_cast<size_t>(index % static_cast<int64_t>(list.size()))];
}

SynthClip synth_clip(const std::string& kind, uint64_t seed, int64_t index) {
  KindFn fn = nullptr;
  for (const auto& k : kind_table()) {
    if (k.first == kind) fn = k.second;
  }
  if (!fn) throw InvalidArgument("kind '" + kind + "' is not known: use one of " + allowed_kinds());
  if (index < 0) throw InvalidArgument("clip index=" + std::to_string(index) + " is not allowed: it must be >= 0");
  synth::Rng rng = synth::clip_rng(seed, index);
  synth::Scene scene(rng);
  scene.facts.kind = kind;
  fn(scene);
  at::Tensor joints = scene.finish();  // [2, T, 22, 3]
  SynthClip clip;
  clip.kind = kind;
  clip.captions = synth::make_captions(scene.facts, rng);
  clip.side_word = synth::side_word(scene.facts);
  clip.interaction = Interaction::from_joints(joints, clip.captions.front(), static_cast<int64_t>(seed));
  for (const synth::Contact& c : scene.contacts) clip.contacts.push_back({c.joint_a, c.joint_b, c.first, c.last});
  return clip;
}

}  // namespace hitmm
