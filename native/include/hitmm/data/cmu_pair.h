// Import of two people recorded together in a pair of BVH files (the CMU two-person captures:
// ROOT Hips + 30 joints, Y-up, 120 fps, one unit = 0.056444 m, frame 0 a T-pose) into a 22-joint
// Interaction at 30 fps in one world frame with the floor at y = 0.
#pragma once
#include <string>

#include <ATen/core/Tensor.h>

#include "hitmm/motion/bvh.h"
#include "hitmm/motion/interaction.h"

namespace hitmm {

struct CmuPairOptions {
  double metres_per_unit = 0.056444;  // (1 / 0.45) * 2.54 / 100, the cgspeed conversion
  double fps = 30.0;                  // output rate
  bool skip_first_frame = true;       // frame 0 is the converter's T-pose
  std::string text;                   // the Interaction's text
};

// The 22 SMPL joints from a CMU skeleton: [n_frames, 22, 3] in metres at the file's rate.
// FormatError naming the file when a CMU joint the mapping needs is missing.
at::Tensor cmu_to_smpl22(const BvhData& bvh, double metres_per_unit, const std::string& source);

// Linear resampling of frames [T, ...] from src_fps to dst_fps (first frame kept).
at::Tensor resample_frames(const at::Tensor& frames, double src_fps, double dst_fps);

// Both files must have the same frame count and frame time (FormatError otherwise).
Interaction import_cmu_pair(const std::string& bvh_person1, const std::string& bvh_person2,
                            const CmuPairOptions& options = {});

}  // namespace hitmm
