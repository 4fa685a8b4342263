#include "hitmm/tokenizer/tokenizer_losses.h"

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/core/tensor_checks.h"

namespace hitmm {

namespace {

constexpr int n_position_dims = 3 * n_joints;
const std::vector<int64_t> foot_joints = {l_ankle, l_foot, r_ankle, r_foot};
const std::vector<int64_t> hand_joints = {l_wrist, r_wrist};

at::Tensor masked_mean(const at::Tensor& values, const at::Tensor& weights, const WeightTotal& total) {
  auto denominator = total ? total(weights.sum().detach()) : weights.sum();
  return (values * weights).sum() / denominator.clamp_min(1.0);
}

// [B, T, 262] normalised -> joint positions [B, T, 22, 3] in metres.
at::Tensor positions_of(const at::Tensor& denormalised) {
  auto sizes = denormalised.sizes();
  return denormalised.narrow(-1, feature_block::positions, n_position_dims)
      .reshape({sizes[0], sizes[1], n_joints, 3});
}

at::Tensor bone_lengths_of(const at::Tensor& positions) {  // [B, T, 22, 3] -> [B, T, 21]
  std::vector<int64_t> children, parents;
  for (int j = 1; j < n_joints; ++j) {
    children.push_back(j);
    parents.push_back(joint_parents[static_cast<size_t>(j)]);
  }
  auto child = positions.index_select(2, at::tensor(children, at::kLong));
  auto parent = positions.index_select(2, at::tensor(parents, at::kLong));
  return (child - parent).norm(2, -1);
}

}  // namespace

std::vector<std::pair<std::string, double>> TokenizerLosses::values() const {
  return {{"reconstruction", reconstruction.item<double>()},
          {"commitment", commitment.item<double>()},
          {"velocity", velocity.item<double>()},
          {"foot_contact", foot_contact.item<double>()},
          {"bone_length", bone_length.item<double>()},
          {"trajectory", trajectory.item<double>()},
          {"hands", hands.item<double>()},
          {"total", total.item<double>()}};
}

TokenizerLosses tokenizer_losses(const at::Tensor& prediction, const at::Tensor& target,
                                 const at::Tensor& commitment, const at::Tensor& mean,
                                 const at::Tensor& std, const LossConfig& weights,
                                 const at::Tensor& frame_mask, const WeightTotal& total,
                                 FeatureSpace space) {
  expect_shape(prediction, {-1, -1, n_feature_dims}, "prediction");
  expect_shape(target, {prediction.size(0), prediction.size(1), n_feature_dims}, "target");
  expect_shape(mean, {n_feature_dims}, "mean");
  expect_shape(std, {n_feature_dims}, "std");
  if (!commitment.defined() || commitment.numel() != 1) {
    throw InvalidArgument("commitment must be a scalar tensor, got " + shape_string(commitment));
  }
  const int64_t B = prediction.size(0), T = prediction.size(1);
  auto options = prediction.options();
  at::Tensor mask = frame_mask.defined() ? frame_mask.to(options) : at::ones({B, T}, options);
  expect_shape(mask, {B, T}, "frame_mask");
  auto m = mask.unsqueeze(-1);  // [B, T, 1]
  auto mean_f = mean.to(options), std_f = std.to(options);

  TokenizerLosses out;
  auto rec = at::smooth_l1_loss(prediction, target, at::Reduction::None);  // [B, T, 262]
  out.reconstruction = masked_mean(rec, m.expand_as(rec), total);
  out.commitment = commitment.reshape({});

  auto pred_metric = prediction * std_f + mean_f;
  auto gt_metric = target * std_f + mean_f;
  auto pred_pos = positions_of(pose_of(pred_metric, space));  // [B, T, 22, 3], pelvis X/Z at 0
  auto gt_pos = positions_of(pose_of(gt_metric, space));
  auto vel_std = std_f.narrow(0, feature_block::velocities, n_position_dims)
                     .reshape({n_joints, 3});  // [22, 3]
  if (T >= 2) {
    auto dp_pred = pred_pos.narrow(1, 1, T - 1) - pred_pos.narrow(1, 0, T - 1);  // [B, T-1, 22, 3]
    auto dp_gt = gt_pos.narrow(1, 1, T - 1) - gt_pos.narrow(1, 0, T - 1);
    auto pair = (mask.narrow(1, 1, T - 1) * mask.narrow(1, 0, T - 1))
                    .unsqueeze(-1)
                    .unsqueeze(-1);  // [B, T-1, 1, 1]
    auto vel_err = (dp_pred - dp_gt).abs() / vel_std;
    out.velocity = masked_mean(vel_err, pair.expand_as(vel_err), total);

    auto feet = at::tensor(foot_joints, at::kLong);
    auto foot_speed = (dp_pred.index_select(2, feet).abs() / vel_std.index_select(0, feet));
    auto contact = gt_metric.narrow(-1, feature_block::contacts, 4)
                       .narrow(1, 0, T - 1)
                       .gt(0.5)
                       .to(options);                                    // [B, T-1, 4]
    auto where = (contact.unsqueeze(-1) * pair).expand_as(foot_speed);  // [B, T-1, 4, 3]
    out.foot_contact = masked_mean(foot_speed, where, total);
  } else {
    out.velocity = at::zeros({}, options);
    out.foot_contact = at::zeros({}, options);
  }

  auto pos_scale = std_f.narrow(0, feature_block::positions, n_position_dims).mean();
  auto bone_err = (bone_lengths_of(pred_pos) - bone_lengths_of(gt_pos)).abs() / pos_scale;
  out.bone_length = masked_mean(bone_err, m.expand_as(bone_err), total);  // [B, T, 21]

  auto root_steps = [&](const at::Tensor& metric) {  // [B, T, 262] -> [B, T, 2] pelvis X/Z steps
    auto v = metric.narrow(-1, feature_block::velocities + 3 * pelvis, 3);
    return at::stack({v.select(-1, 0), v.select(-1, 2)}, -1) * m;
  };
  // Root-relative: the path integrated from the pelvis velocities; anchored: the path the pelvis
  // channels hold.
  auto traj_err = (space == FeatureSpace::anchored
                       ? (anchor_path(pred_metric) - anchor_path(gt_metric)) * m
                       : at::cumsum(root_steps(pred_metric), 1) - at::cumsum(root_steps(gt_metric), 1))
                      .abs() /
                  pos_scale;  // [B, T, 2]
  out.trajectory = masked_mean(traj_err, m.expand_as(traj_err), total);

  auto hands = at::tensor(hand_joints, at::kLong);
  auto hand_err = (pred_pos.index_select(2, hands) - gt_pos.index_select(2, hands)).abs() / pos_scale;  // [B, T, 2, 3]
  out.hands = masked_mean(hand_err, m.unsqueeze(-1).expand_as(hand_err), total);

  out.total = weights.reconstruction * out.reconstruction + weights.commitment * out.commitment +
              weights.velocity * out.velocity + weights.foot_contact * out.foot_contact +
              weights.bone_length * out.bone_length + weights.trajectory * out.trajectory +
              weights.hands * out.hands;
  return out;
}

}  // namespace hitmm
