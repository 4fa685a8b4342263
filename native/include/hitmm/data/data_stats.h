// Statistics and physical checks of an InterHuman-layout dataset (real or generated):
// clips per kind, lengths, caption vocabulary, foot sliding, ground penetration, the distance
// between the two bodies and, where contacts.tsv names them, the distance of touching joints.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <ATen/core/Tensor.h>

#include "hitmm/data/action_specs.h"
#include "hitmm/data/interaction_accuracy.h"

namespace hitmm {

// Physical measurements of one clip, joints [2, T, 22, 3] (metres, Y-up, floor y = 0).
struct ClipPhysics {
  // Horizontal speed (cm/frame) of l_ankle, l_foot, r_ankle, r_foot on the frames where
  // foot_contacts (features.h) flags that joint in contact, both persons.
  std::vector<double> slide_cm;
  double penetration_max_cm = 0;   // lowest joint below y = 0, worst frame
  double penetration_mean_cm = 0;  // mean over frames and persons of max(0, -lowest y)
  double min_pelvis_distance_m = 0;
  double min_trunk_distance_m = 0; // closest approach of the two trunk polylines (pelvis..head)
};
ClipPhysics measure_clip_physics(const at::Tensor& joints);
// Distances (cm) between joint_a of person1 and joint_b of person2 on frames [first, last].
std::vector<double> joint_distances_cm(const at::Tensor& joints, int joint_a, int joint_b, int64_t first,
                                       int64_t last);

struct KindStats {
  int64_t clips = 0;
  double min_pelvis_distance_m = 1e9;
  double min_trunk_distance_m = 1e9;
  int64_t contact_frames = 0;
  double contact_mean_cm = 0;
  double contact_max_cm = 0;
};

struct DataStats {
  int64_t clips = 0;
  int64_t frames = 0;
  std::map<std::string, KindStats> kinds;  // "unknown" without kinds.tsv
  std::vector<int64_t> length_seconds;     // bin k: clips longer than k s, up to k+1 s; bin 10: > 10 s
  int64_t captions = 0;
  int64_t vocabulary = 0;
  int64_t slide_samples = 0;
  double slide_mean_cm = 0;
  double slide_p95_cm = 0;
  double penetration_max_cm = 0;
  double penetration_mean_cm = 0;
  double handshake_max_cm = -1;  // -1 when the dataset has no handshake contacts
  std::map<std::string, KindContactSpec> contact_specs;  // derived from contacts.tsv
  std::map<std::string, KindActionSpecs> action_specs;   // derived from the kinds' clips (action_specs.h)
  std::vector<KindAccuracy> accuracy;                    // the ground truth graded against itself
  std::vector<std::string> nonfinite_clips;  // ids (sorted) of clips whose positions hold NaN or
                                             // infinity: left out of every figure, a failed check
};

// Reads every clip listed in kinds.tsv (else in train/val/test.txt) under `root`.
// IoError / FormatError name the file that cannot be read.
DataStats compute_data_stats(const std::string& root, int threads = 2);

struct StatsThresholds {
  double slide_cm = 1.0;        // mean and 95th percentile of foot sliding in contact
  double penetration_cm = 1.0;  // worst ground penetration
  double handshake_cm = 6.0;    // worst right-hand distance during a handshake
};
struct StatsCheck {
  std::string name;
  double value = 0;
  double limit = 0;
  bool pass = true;
};
std::vector<StatsCheck> check_data_stats(const DataStats& stats, const StatsThresholds& limits = {});
std::string format_data_stats(const DataStats& stats, const std::vector<StatsCheck>& checks);

}  // namespace hitmm
