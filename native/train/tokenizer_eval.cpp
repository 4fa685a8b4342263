#include "hitmm/train/tokenizer_eval.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "hitmm/motion/features.h"
#include "hitmm/motion/skeleton.h"
#include "hitmm/tokenizer/motion_tokenizer.h"

namespace hitmm {

std::string TokenizerEval::to_json() const {
  nlohmann::json j = {{"name", name},         {"n_clips", n_clips},
                      {"n_frames", n_frames}, {"mpjpe_mm", mpjpe_mm}, {"local_mpjpe_mm", local_mpjpe_mm},
                      {"usage", usage},       {"perplexity", perplexity}};
  return j.dump(2);
}

std::string TokenizerEval::summary() const {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(1);
  out << name << ": MPJPE " << mpjpe_mm << " mm (pose alone " << local_mpjpe_mm << " mm) over " << n_clips
      << " clips; usage";
  for (double u : usage) out << " " << static_cast<int>(std::round(u * 100)) << "%";
  out << "; perplexity";
  for (double p : perplexity) out << " " << p;
  return out.str();
}

TokenizerEval evaluate_tokenizer(RvqVae& model, const InterHumanDataset& data,
                                 const Normalizer& normalizer, const std::string& name,
                                 int64_t max_clips) {
  torch::NoGradGuard no_grad;
  const bool was_training = model->is_training();
  model->eval();
  TokenizerEval out;
  out.name = name;
  double error_sum = 0.0, local_sum = 0.0;
  std::vector<torch::Tensor> all_tokens;
  const int64_t n = max_clips < 0 ? static_cast<int64_t>(data.size())
                                  : std::min<int64_t>(max_clips, static_cast<int64_t>(data.size()));
  for (int64_t i = 0; i < n; ++i) {
    const auto& clip = data.clip(static_cast<size_t>(i));
    auto pair = encode_pair(clip.joints, clip.rotations);
    auto features = torch::stack({pair.person1, pair.person2});       // [2, T-1, 262]
    const int64_t T = features.size(1);
    auto coded = tokenize_motion(model, normalizer, features);             // [2, n, Q], [2, 2]
    auto decoded = detokenize_motion(model, normalizer, coded.tokens, coded.starts).narrow(1, 0, T);
    auto& tokens = coded.tokens;
    auto predicted = decoded.narrow(-1, feature_block::positions, 66).reshape({2, T, n_joints, 3});
    auto truth = features.narrow(-1, feature_block::positions, 66).reshape({2, T, n_joints, 3});
    error_sum += (predicted - truth).norm(2, -1).sum().item<double>();
    auto root_xz = [](const torch::Tensor& p) {  // [2, T, 22, 3] -> pelvis X/Z per frame [2, T, 1, 3]
      auto r = p.narrow(2, 0, 1).clone();
      r.select(-1, 1).zero_();
      return r;
    };
    local_sum += ((predicted - root_xz(predicted)) - (truth - root_xz(truth))).norm(2, -1).sum().item<double>();
    out.n_frames += 2 * T;
    all_tokens.push_back(tokens.reshape({-1, tokens.size(-1)}));
  }
  out.n_clips = n;
  out.mpjpe_mm = n > 0 ? 1000.0 * error_sum / static_cast<double>(out.n_frames * n_joints) : 0.0;
  out.local_mpjpe_mm = n > 0 ? 1000.0 * local_sum / static_cast<double>(out.n_frames * n_joints) : 0.0;
  if (!all_tokens.empty()) {
    auto tokens = torch::cat(all_tokens).unsqueeze(0);                 // [1, N, Q]
    auto usage = code_usage(tokens, model->n_codes());                 // [Q, n_codes]
    auto perplexity = code_perplexity(tokens, model->n_codes());       // [Q]
    for (int64_t q = 0; q < usage.size(0); ++q) {
      out.usage.push_back((usage[q] > 0).sum().item<double>() / static_cast<double>(model->n_codes()));
      out.perplexity.push_back(perplexity[q].item<double>());
    }
  }
  if (was_training) model->train();
  return out;
}

}  // namespace hitmm
