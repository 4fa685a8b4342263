#include "hitmm/data/cmu_pair.h"

#include <cmath>

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/skeleton.h"

namespace hitmm {

namespace {

// Each SMPL joint as a point on a CMU bone: lerp(from, to, t). CMU's spine has two segments where
// SMPL has three, and its collar bones start at the chest: SMPL's spine2 and collars are placed
// halfway along the CMU bones that hold them.
struct JointSource {
  int joint;
  const char* from;
  const char* to;
  double t;
};

constexpr JointSource cmu_sources[n_joints] = {
    {pelvis, "Hips", "Hips", 0.0},
    {l_hip, "LeftUpLeg", "LeftUpLeg", 0.0},
    {r_hip, "RightUpLeg", "RightUpLeg", 0.0},
    {spine1, "Spine", "Spine", 0.0},
    {l_knee, "LeftLeg", "LeftLeg", 0.0},
    {r_knee, "RightLeg", "RightLeg", 0.0},
    {spine2, "Spine", "Spine1", 0.5},
    {l_ankle, "LeftFoot", "LeftFoot", 0.0},
    {r_ankle, "RightFoot", "RightFoot", 0.0},
    {spine3, "Spine1", "Spine1", 0.0},
    {l_foot, "LeftToeBase", "LeftToeBase", 0.0},
    {r_foot, "RightToeBase", "RightToeBase", 0.0},
    {neck, "Neck1", "Neck1", 0.0},
    {l_collar, "LeftShoulder", "LeftArm", 0.5},
    {r_collar, "RightShoulder", "RightArm", 0.5},
    {head, "Head", "Head", 0.0},
    {l_shoulder, "LeftArm", "LeftArm", 0.0},
    {r_shoulder, "RightArm", "RightArm", 0.0},
    {l_elbow, "LeftForeArm", "LeftForeArm", 0.0},
    {r_elbow, "RightForeArm", "RightForeArm", 0.0},
    {l_wrist, "LeftHand", "LeftHand", 0.0},
    {r_wrist, "RightHand", "RightHand", 0.0},
};

int require_joint(const BvhData& bvh, const char* name, const std::string& source) {
  int index = bvh.find_joint(name);
  if (index < 0) {
    throw FormatError(source + ": joint '" + name +
                      "' is missing: the CMU mapping needs the cgspeed CMU skeleton (Hips + 30 joints)");
  }
  return index;
}

}  // namespace

at::Tensor cmu_to_smpl22(const BvhData& bvh, double metres_per_unit, const std::string& source) {
  if (!(metres_per_unit > 0)) throw InvalidArgument("metres_per_unit must be > 0");
  if (bvh.n_frames < 1) throw FormatError(source + ": the file holds no frames");
  auto global = bvh.global_positions();  // [F, J, 3] file units, float64
  std::vector<at::Tensor> joints;
  for (const auto& s : cmu_sources) {
    auto a = global.select(1, require_joint(bvh, s.from, source));
    auto b = global.select(1, require_joint(bvh, s.to, source));
    joints.push_back(a + (b - a) * s.t);
  }
  return (at::stack(joints, 1) * metres_per_unit).to(at::kFloat);  // [F, 22, 3]
}

at::Tensor resample_frames(const at::Tensor& frames, double src_fps, double dst_fps) {
  if (!(src_fps > 0) || !(dst_fps > 0)) throw InvalidArgument("frame rates must be > 0");
  const int64_t n = frames.size(0);
  if (n < 1) throw InvalidArgument("resample_frames needs at least one frame");
  const double duration = (n - 1) / src_fps;
  const int64_t m = static_cast<int64_t>(std::floor(duration * dst_fps + 1e-6)) + 1;
  std::vector<at::Tensor> out;
  for (int64_t k = 0; k < m; ++k) {
    const double x = std::min(k * src_fps / dst_fps, static_cast<double>(n - 1));
    const int64_t i = std::min(static_cast<int64_t>(std::floor(x)), n - 1);
    const int64_t j = std::min(i + 1, n - 1);
    const double w = x - i;
    out.push_back(frames[i] * (1.0 - w) + frames[j] * w);
  }
  return at::stack(out);  // [m, ...]
}

Interaction import_cmu_pair(const std::string& path1, const std::string& path2,
                            const CmuPairOptions& options) {
  BvhData a = read_bvh(path1), b = read_bvh(path2);
  if (a.n_frames != b.n_frames || std::abs(a.frame_time - b.frame_time) > 1e-9) {
    throw FormatError(path1 + " and " + path2 + " are not one take: " + std::to_string(a.n_frames) +
                      " vs " + std::to_string(b.n_frames) + " frames, frame time " +
                      std::to_string(a.frame_time) + " vs " + std::to_string(b.frame_time) + " s");
  }
  const int64_t first = options.skip_first_frame ? 1 : 0;
  if (a.n_frames - first < 2) {
    throw FormatError(path1 + ": needs at least 2 motion frames, has " +
                      std::to_string(a.n_frames - first));
  }
  std::vector<at::Tensor> persons;
  for (auto* item : {&a, &b}) {
    const std::string& source = item == &a ? path1 : path2;
    auto joints = cmu_to_smpl22(*item, options.metres_per_unit, source).slice(0, first);
    persons.push_back(resample_frames(joints, 1.0 / item->frame_time, options.fps));
  }
  auto joints = at::stack(persons);                 // [2, T, 22, 3]
  joints.select(-1, 1).sub_(joints.select(-1, 1).min());  // floor at y = 0 over both persons
  return Interaction::from_joints(joints, options.text, -1, options.fps);
}

}  // namespace hitmm
