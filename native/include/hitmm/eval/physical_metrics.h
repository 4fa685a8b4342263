// Physical plausibility of an interaction, which no paper table reports:
//   foot_slide_cm       horizontal speed (cm/frame) of a foot joint on frames where its contact
//                       flag (features.h thresholds) is set, mean over such samples
//   penetration_cm      mean over frames and persons of how far the lowest joint is below y = 0
//   interpenetration    fraction of frames on which the two trunks (pelvis, spine1-3, neck, head)
//                       come closer than trunk_contact_m, i.e. the bodies pass into each other
//                       (trunk_overlap_fraction, interaction_accuracy.h)
//   jitter              mean magnitude of the third difference of joint positions (m/s^3)
//   swapped             1 when, on some frame, each person is nearer the other's starting place
//                       than their own (the two persons trade places), else 0
// A set of clips is summarised by the mean of each figure (swapped becomes the swap rate).
#pragma once
#include <vector>

#include <ATen/core/Tensor.h>

#include "hitmm/data/interaction_accuracy.h"

namespace hitmm {

constexpr double trunk_contact_m = trunk_overlap_m;

struct PhysicalMetrics {
  double foot_slide_cm = 0.0;
  double penetration_cm = 0.0;
  double interpenetration = 0.0;
  double jitter = 0.0;
  double swapped = 0.0;
};

// joints [2, T, 22, 3] (T >= 4), metres, Y-up, floor y = 0.
PhysicalMetrics measure_physics(const at::Tensor& joints, double fps = 30.0);
// The mean of each field over the clips, each clip counting once.
PhysicalMetrics mean_physics(const std::vector<PhysicalMetrics>& clips);

}  // namespace hitmm
