// What each person does in a kind, read from the data rather than written per kind: the action
// measure of a one-person edit ("the second person waves": does person 2 wave?).
//
// For one person of a clip, over a stretch of frames (joints [2, T, 22, 3], metres, Y-up):
//   hand_above_head  the highest a wrist comes above the person's head           (m)
//   foot_raised      the most one ankle is above the other                        (m)
//   head_drop        the head's highest minus its lowest height                   (m)
//   toward_other     the most the pelvis moves toward the other within any 1 s,
//                    along the horizontal direction to the other at that second's start (m)
//   away_from_other  the same away from the other                                 (m)
//   hand_reach       the farthest a wrist comes in front of the pelvis, along the
//                    horizontal direction to the other                            (m)
//   speed            the pelvis's horizontal path length per second               (m/s)
// Every measure grows with the action, and all but the speed (a mean) are maxima over the
// stretch, so a stretch of 1-3 s that holds the action measures as the whole clip does.
//
// A kind's spec for person p is the measure that best tells its clips from the other kinds'
// clips: for each measure, the threshold among the kind's values that maximises (kind's clips at
// or above it) - (other kinds' clips at or above it); the measure with the largest such margin,
// kept when the margin is at least min_action_margin and the kind has min_action_clips clips.
// A kind whose person does nothing that sets it apart (walking side by side, person 2 of a bow
// answered by nothing) has no spec for that person. Nothing here knows a kind by name.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

namespace hitmm {

enum class ActionMeasure { hand_above_head, foot_raised, head_drop, toward_other, away_from_other, hand_reach, speed };
constexpr size_t n_action_measures = 7;
const char* action_measure_name(ActionMeasure m);

constexpr double min_action_margin = 0.5;
constexpr int64_t min_action_clips = 5;
constexpr int64_t action_clips_per_kind = 60;  // clips read per kind to derive the specs

// The measures of `person` (0 or 1) over all frames of joints [2, T, 22, 3] at `fps`, T >= 1.
std::array<double, n_action_measures> action_measures(const at::Tensor& joints, int person, double fps);

struct ActionSpec {
  std::string kind;
  int person = 0;
  ActionMeasure measure = ActionMeasure::hand_above_head;
  double threshold = 0;    // the action happens when the measure is at or above it
  double kind_rate = 0;    // of the kind's clips that reach it
  double others_rate = 0;  // of the other kinds' clips that reach it
  int64_t clips = 0;       // the kind's clips it was derived from
};

// Both persons' specs of a kind (none where the person has no defining action).
using KindActionSpecs = std::array<std::optional<ActionSpec>, 2>;

// Specs from clips given as their measures: measures[c][p] of clip c and person p, kinds[c].
std::map<std::string, KindActionSpecs> derive_action_specs(
    const std::vector<std::array<std::array<double, n_action_measures>, 2>>& measures,
    const std::vector<std::string>& kinds);
// Specs from the roots' clips listed in kinds.tsv, the first action_clips_per_kind ids of each
// kind (sorted) per root, at `fps`.
std::map<std::string, KindActionSpecs> derive_action_specs(const std::vector<std::string>& roots, double fps);

// Whether the spec's person does its action in joints [2, T, 22, 3].
bool action_happens(const at::Tensor& joints, const ActionSpec& spec, double fps);

// "person 2: away_from_other >= 0.31 m (kind 0.83, others 0.07; 60 clips)".
std::string describe_action_spec(const ActionSpec& spec);

}  // namespace hitmm
