// The rows graded from a clip's own tokens: the tokenizer's reconstruction and its two ablations
// (evaluation.h).
#include <torch/torch.h>

#include "evaluation_phases.h"
#include "hitmm/model/crossover.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/root_relative.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/residual_sampler.h"
#include "hitmm/tokenizer/motion_tokenizer.h"
#include "hitmm/tokenizer/quantizer.h"

namespace hitmm::evaluation {

const char* const fixed_row_names[n_fixed_rows] = {
    "Tokenizer reconstruction", "Reconstruction, estimated placement", "Data's base layer, TRT's residual layers"};

// A clip through the model's tokenizer and back (no generation): the ceiling the tokens set.
// Graded like a generated interaction: decoded joints and rotations -> evaluator features.
// Two ablations split what generation costs: `estimated_placement` starts person 2 where the
// model's placement estimator puts it from the caption and the decoded motion, as
// generation does; `trt_residuals` keeps the data's base layer and lets the TRT sample the
// residual layers.
std::array<Decoded, n_fixed_rows> reconstruct(const GeneratorModel& m, const at::Tensor& joints,
                                              const at::Tensor& rotations, const std::string& caption,
                                              const SamplingOptions& sampling, uint64_t seed) {
  const auto pair = encode_pair(joints, rotations);
  auto features = torch::stack({pair.person1, pair.person2});  // [2, T-1, 262] person 1's frame
  RvqVae tokenizer = m.tokenizer;
  const auto t = tokenize_motion(tokenizer, m.normalizer, features);  // tokens [2, n, Q]
  // Normalised features in the tokenizer's form [2, 4n, 262] (placed at starts [2, 2] when
  // root-relative) -> graded motion.
  const auto graded = [&](const at::Tensor& local, const at::Tensor& starts) {
    auto back = from_space(m.normalizer.denormalize(local), tokenizer->config().feature_space(),
                           starts.to(torch::kFloat))
                    .narrow(1, 0, features.size(1));
    const auto a = decode_features(back[0]), b = decode_features(back[1]);
    auto decoded_joints = torch::stack({a.positions, b.positions});     // [2, T, 22, 3]
    auto decoded_rotations = torch::stack({a.rotations, b.rotations});  // [2, T, 22, 4]
    return Decoded{evaluator_features(decoded_joints, decoded_rotations), decoded_joints};
  };
  std::array<Decoded, n_fixed_rows> out;
  const auto local = tokenizer->decode(t.tokens);  // [2, 4n, 262]
  out[reconstruction] = graded(local, t.starts);
  const auto cond = m.text->encode_tokens(m.text->tokenize({caption}));  // [1, Dt]
  PlacementEstimator placement = m.placement;
  const auto input = placement_input(m.normalizer, local.unsqueeze(0), torch::full({1}, features.size(1), torch::kLong));
  const auto offset = placement->forward(cond, input)[0];  // [2]
  out[estimated_placement] = graded(local, torch::stack({t.starts[0], t.starts[0] + offset}));

  const int64_t n = t.tokens.size(1);
  const auto lengths = torch::full({1}, n, torch::kLong);
  const auto merged = crossover_merge(t.tokens.narrow(0, 0, 1), t.tokens.narrow(0, 1, 1), lengths, -1);  // [1, 2n, Q]
  Trt trt = m.trt;
  const auto filled = sample_residual_layers(trt, cond, lengths, merged.select(2, 0), {},
                                             torch::ones({1, 2 * n}, torch::kBool), sampling,
                                             seeded_generator(seed));  // [1, 2n, Q]
  const auto [first_person, second_person] = crossover_split(filled, lengths, -1);  // [1, n, Q] each
  out[trt_residuals] = graded(tokenizer->decode(torch::cat({first_person, second_person})), t.starts);
  return out;
}

}  // namespace hitmm::evaluation
