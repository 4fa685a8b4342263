// Retiming a realised person: the clip played slower or faster ("slowly", "quickly").
#pragma once
#include <vector>

#include "synth_body.h"

namespace hitmm::synth {

// Joints resampled to `frames` frames spanning the same motion (frame t' shows source time
// t' * (n - 1) / (frames - 1)), linearly between source frames, then every bone set back to its
// length from the root down so the skeleton stays rigid.
std::vector<Pose> retime(const std::vector<Pose>& joints, int frames);

}  // namespace hitmm::synth
