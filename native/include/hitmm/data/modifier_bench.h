// Are the modifiers a caption asks for visible in the motion? For each clip (joints of the two
// persons, its kind and the caption it was made from) the bench reads what the caption asks for
// (slowly / quickly, big / small, angrily / happily / shyly, with the left / right hand or leg,
// twice / three times, from far away / up close; the training and held-out words alike) and
// measures it on person1, the active person:
//   speed       clip duration, and the peak speed of the faster wrist (5-frame average)
//   amplitude   a kind's own extent: swing of the waving / shaking / patting / gesturing wrist,
//               head travel of a bow, the pushed person's retreat, foot height of a kick, a jump's
//               rise, the forward lean of a punch
//   emotion     head pitch (radians, + down) and clip duration
//   side        which wrist (ankle for a leg) travels further relative to the pelvis
//   repeats     peaks of a kind's repeated motion: punches, pats, bows, jumps, claps
//   distance    the distance between the two pelvises on the first frame
// Groups are compared within each kind and the per-kind ratios averaged (weighted by the smaller
// group), so kinds that allow a modifier more often do not bias the comparison.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

namespace hitmm {

struct ModifierClip {
  std::string id;
  std::string kind;
  std::string caption;
  at::Tensor joints;  // [2, T, 22, 3], metres, Y-up, 30 fps
};

struct ModifierCheck {
  std::string modifier;  // e.g. "slowly vs quickly"
  std::string measure;   // e.g. "duration (s)"
  int64_t n_a = 0, n_b = 0;
  double value_a = 0, value_b = 0;  // means over the two groups (all kinds)
  double score = 0;                 // matched ratio a / b, or the fraction obeyed
  std::string rule;                 // what `score` must reach, e.g. ">= 1.25"
  double limit = 0;
  bool pass = false;
};

// Reads clips `ids` (all of kinds.tsv when empty) of an InterHuman-format folder: kinds from
// kinds.tsv, the first caption of <captions>/<id>.txt.
std::vector<ModifierClip> load_modifier_clips(const std::string& root, const std::string& captions = "annots",
                                              const std::vector<std::string>& ids = {});
std::vector<ModifierCheck> measure_modifiers(const std::vector<ModifierClip>& clips);
std::string format_modifier_checks(const std::vector<ModifierCheck>& checks);

}  // namespace hitmm
