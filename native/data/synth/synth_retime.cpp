#include "synth_retime.h"

#include "hitmm/motion/skeleton.h"

namespace hitmm::synth {

std::vector<Pose> retime(const std::vector<Pose>& joints, int frames) {
  const int n = static_cast<int>(joints.size());
  if (n < 2 || frames < 2 || frames == n) return joints;
  std::array<double, 22> bone{};
  for (int j = 1; j < 22; ++j) bone[j] = norm(joints[0][j] - joints[0][joint_parents[j]]);
  std::vector<Pose> out(frames);
  for (int t = 0; t < frames; ++t) {
    const double src = static_cast<double>(t) * (n - 1) / (frames - 1);
    const int i = std::min(n - 2, static_cast<int>(src));
    const double u = src - i;
    Pose raw;
    for (int j = 0; j < 22; ++j) raw[j] = lerp(joints[i][j], joints[i + 1][j], u);
    Pose& p = out[t];
    p[0] = raw[0];
    for (int j = 1; j < 22; ++j) {
      const int parent = joint_parents[j];
      p[j] = p[parent] + normalized(raw[j] - raw[parent]) * bone[j];
    }
  }
  return out;
}

}  // namespace hitmm::synth
