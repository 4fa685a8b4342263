#include "hitmm/motion/root_relative.h"

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

void check_features(const at::Tensor& features, const char* name) {
  if (!features.defined() || features.dim() < 2 || features.size(-1) != n_feature_dims ||
      features.size(-2) < 1) {
    throw InvalidArgument(std::string(name) + " must be [..., T, 262] with T >= 1, got " +
                          shape_string(features));
  }
}

// [..., T, 262] -> the X/Z of every joint position [..., T, 22, 2] (a copy).
at::Tensor joint_xz(const at::Tensor& features) {
  auto sizes = features.sizes().vec();
  sizes.back() = n_joints;
  sizes.push_back(3);
  auto p = features.narrow(-1, feature_block::positions, 3 * n_joints).reshape(sizes);
  return at::stack({p.select(-1, 0), p.select(-1, 2)}, -1);
}

// Adds offset [..., T, 2] to the X/Z of every joint position of features [..., T, 262].
at::Tensor shift_xz(const at::Tensor& features, const at::Tensor& offset) {
  auto out = features.clone();
  auto sizes = features.sizes().vec();
  sizes.back() = n_joints;
  sizes.push_back(3);
  auto p = out.narrow(-1, feature_block::positions, 3 * n_joints).view(sizes);  // [..., T, 22, 3]
  p.select(-1, 0).add_(offset.select(-1, 0).unsqueeze(-1));
  p.select(-1, 2).add_(offset.select(-1, 1).unsqueeze(-1));
  return out;
}

// Writes xz [..., T, 2] into the pelvis X/Z position channels of features [..., T, 262] (in place;
// the tensor must be contiguous).
void set_pelvis_xz(at::Tensor& features, const at::Tensor& xz) {
  features.select(-1, feature_block::positions + 3 * pelvis).copy_(xz.select(-1, 0));
  features.select(-1, feature_block::positions + 3 * pelvis + 2).copy_(xz.select(-1, 1));
}

}  // namespace

at::Tensor to_root_relative(const at::Tensor& features) {
  check_features(features, "features");
  auto root = joint_xz(features).select(-2, pelvis);  // [..., T, 2]
  return shift_xz(features.contiguous(), -root);
}

at::Tensor root_start(const at::Tensor& features) {
  check_features(features, "features");
  return joint_xz(features).select(-3, 0).select(-2, pelvis).contiguous();  // [..., 2]
}

at::Tensor pelvis_displacement(const at::Tensor& features) {
  check_features(features, "features");
  auto v = features.narrow(-1, feature_block::velocities + 3 * pelvis, 3);  // [..., T, 3]
  auto step = at::stack({v.select(-1, 0), v.select(-1, 2)}, -1);            // [..., T, 2]
  // The sum of the steps before t: an exclusive cumulative sum.
  return at::cumsum(step, -2) - step;
}

at::Tensor from_root_relative(const at::Tensor& local, const at::Tensor& start) {
  check_features(local, "root-relative features");
  auto batch = local.sizes().vec();
  batch.resize(batch.size() - 2);
  batch.push_back(2);
  expect_shape(start, batch, "start");
  // pelvis[t] = start + the steps before t.
  auto trajectory = pelvis_displacement(local) + start.to(local.dtype()).unsqueeze(-2);  // [..., T, 2]
  return shift_xz(local.contiguous(), trajectory);
}

FeatureSpace parse_feature_space(const std::string& name) {
  if (name == "absolute") return FeatureSpace::absolute;
  if (name == "root_relative") return FeatureSpace::root_relative;
  if (name == "anchored") return FeatureSpace::anchored;
  throw InvalidArgument("feature space \"" + name + "\": allowed are absolute, root_relative, anchored");
}

std::string feature_space_name(FeatureSpace space) {
  switch (space) {
    case FeatureSpace::absolute: return "absolute";
    case FeatureSpace::root_relative: return "root_relative";
    case FeatureSpace::anchored: return "anchored";
  }
  return "?";
}

at::Tensor anchor_path(const at::Tensor& anchored) {
  check_features(anchored, "anchored features");
  return joint_xz(anchored).select(-2, pelvis);  // [..., T, 2]
}

at::Tensor to_anchored(const at::Tensor& features) {
  check_features(features, "features");
  auto root = joint_xz(features).select(-2, pelvis);  // [..., T, 2]
  auto out = shift_xz(features.contiguous(), -root);  // every joint relative, pelvis X/Z = 0
  set_pelvis_xz(out, root);
  return out;
}

at::Tensor from_anchored(const at::Tensor& anchored) {
  auto root = anchor_path(anchored);                   // [..., T, 2]
  auto pose = anchored.contiguous().clone();
  set_pelvis_xz(pose, at::zeros_like(root));
  return shift_xz(pose, root);
}

at::Tensor to_space(const at::Tensor& features, FeatureSpace space) {
  switch (space) {
    case FeatureSpace::root_relative: return to_root_relative(features);
    case FeatureSpace::anchored: return to_anchored(features);
    case FeatureSpace::absolute: break;
  }
  return features;
}

at::Tensor from_space(const at::Tensor& features, FeatureSpace space, const at::Tensor& start) {
  switch (space) {
    case FeatureSpace::root_relative: return from_root_relative(features, start);
    case FeatureSpace::anchored: return from_anchored(features);
    case FeatureSpace::absolute: break;
  }
  return features;
}

at::Tensor pose_of(const at::Tensor& features, FeatureSpace space) {
  if (space == FeatureSpace::absolute) throw InvalidArgument("pose_of: absolute features hold no pose form");
  if (space == FeatureSpace::root_relative) return features;
  auto pose = features.clone();
  set_pelvis_xz(pose, at::zeros_like(anchor_path(features)));
  return pose;
}

}  // namespace hitmm
