// Interaction accuracy: what a person sees in a two-person motion, measured from the joints
// [2, T, 22, 3] (metres, Y-up, floor y = 0) against a reference clip of the data and its kind's
// contact spec (contact_specs.h).
//
// Contact (contact kinds only). A pair of the spec is in touch on a frame when its joints are
// within the pair's touch distance and the contact point's height is in the pair's range.
//   happened   some pattern of the kind has every pair in touch for at least its min_frames
//   best       per pattern and frame, the largest distance over its pairs; its smallest over
//              frames; over patterns the one that happened (else the smallest)
//   onset      the first frame on which a pair of that pattern is in touch, / T
// Relation (every kind); a motion of another length than the reference is resampled linearly
// onto the reference's frames.
//   pelvis error   mean over frames of |pelvis-to-pelvis distance - the reference's|
//   facing error   mean over frames and persons of |facing - the reference's facing|; a
//                  person's facing is the angle (deg, 0-180) between its forward, horizontal and
//                  perpendicular to (r_hip - l_hip) + (r_shoulder - l_shoulder), and the
//                  horizontal direction to the other's pelvis
//   interpenetration  fraction of frames whose trunks come within trunk_overlap_m
// Over the clips of a kind: the contact rate, the median and 90th percentile of the best
// distance, the median |onset - the reference's onset| (clips where both touch), the medians of
// the pelvis and facing errors and the mean interpenetration.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

#include "hitmm/data/contact_specs.h"

namespace hitmm {

constexpr double trunk_overlap_m = 0.2;

// Fraction of frames on which the nearest pair of trunk joints (pelvis, spine1-3, neck, head) of
// the two persons is closer than `closer_than_m`. joints [2, T, 22, 3].
double trunk_overlap_fraction(const at::Tensor& joints, double closer_than_m = trunk_overlap_m);
// Pelvis-to-pelvis distance per frame: joints [2, T, 22, 3] -> [T] (double).
at::Tensor pelvis_distances(const at::Tensor& joints);
// The closest the two persons' hands come: over frames and the four wrist pairs (person 1's
// l_wrist / r_wrist to person 2's), the smallest distance, its frame and joints.
struct ClosestHands {
  double distance_m = 0;
  int64_t frame = 0;
  int joint_a = 0, joint_b = 0;  // person 1's wrist, person 2's wrist
};
ClosestHands closest_hands(const at::Tensor& joints);  // joints [2, T, 22, 3], T >= 1
// Facing angle in degrees per person and frame: joints [2, T, 22, 3] -> [2, T] (double).
at::Tensor facing_angles_deg(const at::Tensor& joints);

struct ContactMeasure {
  bool happened = false;
  double best_m = 0;          // best-frame distance
  int64_t onset = -1;         // first frame in touch, -1 when never
  int64_t frames = 0;         // the clip's length
};
ContactMeasure measure_contact(const at::Tensor& joints, const KindContactSpec& spec);

struct ClipAccuracy {
  std::string kind;
  bool contact_kind = false;
  ContactMeasure contact, reference_contact;
  double pelvis_error_m = 0;
  double facing_error_deg = 0;
  double interpenetration = 0;
  double pelvis_distance_m = 0;  // the motion's median pelvis distance
};
// `spec` may be null (not a contact kind).
ClipAccuracy grade_interaction(const at::Tensor& motion, const at::Tensor& reference, const std::string& kind,
                               const KindContactSpec* spec);

struct KindAccuracy {
  std::string kind;
  int64_t clips = 0;
  bool contact_kind = false;
  double contact_rate = 0;
  double best_median_cm = 0, best_p90_cm = 0;
  double onset_error = 0;       // median |onset - reference onset|, fraction of the clip
  int64_t onset_clips = 0;      // clips where both touch
  double pelvis_error_cm = 0;   // median over clips
  double facing_error_deg = 0;  // median over clips
  double interpenetration = 0;  // mean over clips
  double pelvis_distance_m = 0; // median over clips of the motion's median pelvis distance
};
// One row per kind, in kind order.
std::vector<KindAccuracy> summarize_accuracy(const std::vector<ClipAccuracy>& clips);

// The ground truth graded against itself, per kind, for a folder's clips (kinds.tsv, else the
// split lists and "unknown"), with `specs` (e.g. derived from the same folder); `threads`
// readers in [1, 64]; the clips in `left_out` (e.g. those holding NaN) are not read.
std::vector<KindAccuracy> ground_truth_accuracy(const std::string& root,
                                                const std::map<std::string, KindContactSpec>& specs, int threads = 2,
                                                const std::vector<std::string>& left_out = {});
// A Markdown table of one set of rows (the data stats view).
std::string format_accuracy(const std::vector<KindAccuracy>& rows);

// q-quantile (0..1, linear between order statistics) of values; 0 when empty.
double quantile(std::vector<double> values, double q);

}  // namespace hitmm
