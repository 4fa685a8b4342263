// The tokenizer's training losses. prediction and target are NORMALISED features [B, T, 262];
// mean and std [262] are the normaliser's statistics, used to recover metric quantities
// (x * std + mean). frame_mask [B, T] (bool or 0/1; undefined = every frame) marks real frames.
//
//   reconstruction  smooth L1 (beta 1) over all 262 normalised dims.
//   commitment      passed through (the residual quantizer's MSE(latent, sg(quantized))).
//   velocity        |dp_pred - dp_gt| / std_vel, dp = p[t+1] - p[t] of the POSITION block, so the
//                   predicted positions move like the real ones; std_vel is the std of the matching
//                   velocity-block dim (normalised velocity units). Mean over pairs of real frames.
//   foot_contact    |dp_pred| / std_vel for the foot joints l_ankle, l_foot, r_ankle, r_foot where
//                   the ground-truth contact (block [258:262) > 0.5) at frame t is 1; mean over
//                   those (joint, frame) entries, 0 when there are none.
//   bone_length     |len_pred - len_gt| / mean(std_pos) for the 21 bones (joint, parent); mean
//                   over real frames.
//   trajectory      |traj_pred - traj_gt| / mean(std_pos), traj[t] = sum_{s<t} of the pelvis X/Z
//                   velocity channels (where the body goes; in the root-relative form the velocity
//                   channels are the only carrier of it). Mean over real frames and X/Z.
//   hands           |p_pred - p_gt| / mean(std_pos) of the two wrists, relative to the pelvis:
//                   a touch needs both persons' hands within centimetres, which the
//                   reconstruction's share of the 262 dims does not ask for. Mean over real frames.
//   total           sum of each term times its LossConfig weight.
// Every term is an unweighted scalar; only total is weighted.
//
// Data-parallel training passes `total`, which turns a rank's sum of weights (frames, contact
// entries) into the sum over every rank: each term is then this rank's share of the whole batch's
// term, and the shares (and their gradients) summed over the ranks are what one process holding
// the whole batch computes.
#pragma once
#include <ATen/core/Tensor.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hitmm/tokenizer/tokenizer_config.h"

namespace hitmm {

struct TokenizerLosses {
  at::Tensor reconstruction;
  at::Tensor commitment;
  at::Tensor velocity;
  at::Tensor foot_contact;
  at::Tensor bone_length;
  at::Tensor trajectory;
  at::Tensor hands;
  at::Tensor total;

  // ("reconstruction", value), ... ("total", value) for logging.
  std::vector<std::pair<std::string, double>> values() const;
};

using WeightTotal = std::function<at::Tensor(const at::Tensor&)>;  // scalar -> scalar

TokenizerLosses tokenizer_losses(const at::Tensor& prediction, const at::Tensor& target,
                                 const at::Tensor& commitment, const at::Tensor& mean,
                                 const at::Tensor& std, const LossConfig& weights,
                                 const at::Tensor& frame_mask = {}, const WeightTotal& total = {},
                                 FeatureSpace space = FeatureSpace::root_relative);

}  // namespace hitmm
