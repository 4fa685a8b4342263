#include "hitmm/eval/evaluator_trainer.h"

#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>

#include "hitmm/data/augment.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/eval/metrics.h"
#include "hitmm/motion/features.h"
#include "hitmm/train/train_data.h"
#include "hitmm/train/training_loop.h"
#include "hitmm/core/errors.h"

namespace hitmm {

Normalizer fit_evaluator_normalizer(const at::Tensor& features) {
  const Normalizer plain = Normalizer::fit(features);
  auto std = plain.std().clone();  // [516]
  const int64_t per_person = feature_block::contacts;  // 258: a person's features without foot contacts
  const int64_t blocks[][2] = {{feature_block::positions, feature_block::velocities},
                               {feature_block::velocities, feature_block::rotations},
                               {feature_block::rotations, feature_block::contacts}};
  for (int64_t p = 0; p < 2; ++p) {
    for (const auto& b : blocks) {
      auto block = std.slice(0, p * per_person + b[0], p * per_person + b[1]);
      block.clamp_min_(evaluator_std_floor * block.median().item<double>());
    }
  }
  return Normalizer(plain.mean(), std);
}

namespace {

at::Tensor drop_contacts(const at::Tensor& pair) {  // [2, L, 262] -> [L, 516]
  return torch::cat({pair[0].slice(1, 0, 258), pair[1].slice(1, 0, 258)}, 1);
}

// Off-diagonal pairs with the same caption are masked out of the contrastive logits.
torch::Tensor same_caption_mask(const std::vector<std::string>& captions) {
  const int64_t n = static_cast<int64_t>(captions.size());
  auto mask = torch::zeros({n, n}, torch::kBool);
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < n; ++j)
      if (i != j && captions[i] == captions[j]) mask[i][j] = true;
  return mask;
}

}  // namespace

void EvaluatorTrainOptions::validate() const {
  if (data.empty()) throw InvalidArgument("data: at least one dataset folder is required");
  if (out.empty()) throw InvalidArgument("out: the evaluator file to write is required");
  config.validate();
  if (steps < 1) throw InvalidArgument("steps must be >= 1, got " + std::to_string(steps));
  if (batch_size < 2) throw InvalidArgument("batch_size must be >= 2, got " + std::to_string(batch_size));
  if (!(lr > 0) || !std::isfinite(lr)) throw InvalidArgument("lr must be a positive number");
  if (warmup < 0) throw InvalidArgument("warmup must be >= 0");
  if (save_every < 1) throw InvalidArgument("save_every must be >= 1");
  if (max_frames < 16) throw InvalidArgument("max_frames must be >= 16, got " + std::to_string(max_frames));
  if (max_minutes < 0) throw InvalidArgument("max_minutes must be >= 0");
}

EvalClips load_eval_clips(const std::vector<std::string>& roots, const std::string& split, int64_t max_frames,
                          int64_t max_clips) {
  EvalClips clips;
  for (const auto& root : roots) {
    const auto dataset = load_training_data({root}, split, false);
    for (const auto& clip : dataset.clips()) {
      if (max_clips >= 0 && static_cast<int64_t>(clips.size()) >= max_clips) break;
      const int64_t t = std::min(clip.n_frames(), max_frames);
      auto joints = clip.joints.slice(1, 0, t).contiguous(), rotations = clip.rotations.slice(1, 0, t).contiguous();
      clips.ids.push_back(clip.id);
      clips.roots.push_back(root);
      clips.captions.push_back(clip.captions.front());
      clips.grading_captions.push_back(
          split == "test_phrasing" ? read_captions((std::filesystem::path(root) / "annots" / (clip.id + ".txt")).string()).front()
                                   : clip.captions.front());
      clips.frames.push_back(t);
      clips.features.push_back(evaluator_features(joints, rotations));
      clips.joints.push_back(joints);
      clips.rotations.push_back(rotations);
    }
  }
  if (clips.size() == 0) throw InvalidArgument("the " + split + " split of the data has no clips");
  return clips;
}

EvaluatorTrainResult train_evaluator(const EvaluatorTrainOptions& options) {
  options.validate();
  const auto train = load_training_data(options.data, "train", false);
  if (train.size() < 2) throw InvalidArgument("data: the training split needs at least 2 clips");

  std::vector<std::string> all_captions;
  std::vector<at::Tensor> plain;
  for (const auto& clip : train.clips()) {
    const bool mirrored = mirrors_clip(options.mirror, clip.captions);
    for (const auto& c : clip.captions) {
      all_captions.push_back(c);
      if (mirrored) all_captions.push_back(mirror_caption(c));
    }
    plain.push_back(evaluator_features(clip.joints.slice(1, 0, options.max_frames),
                                       clip.rotations.slice(1, 0, options.max_frames)));
  }
  auto normalizer = fit_evaluator_normalizer(torch::cat(plain, 0));
  plain.clear();

  torch::manual_seed(options.seed);
  Evaluator evaluator(options.config, Vocabulary::build(all_captions), normalizer);
  evaluator->train();
  torch::optim::AdamW optimizer(evaluator->parameters(), torch::optim::AdamWOptions(options.lr).weight_decay(0.01));
  std::mt19937_64 rng(options.seed);
  AugmentOptions augment;
  augment.max_frames = options.max_frames;
  augment.swap_probability = 0.0;               // the captions name who is first
  augment.mirror = options.mirror;
  std::vector<size_t> order(train.size());
  std::iota(order.begin(), order.end(), 0);
  size_t cursor = order.size();

  const int64_t batch = std::min<int64_t>(options.batch_size, static_cast<int64_t>(train.size()));
  auto save = [&](int64_t steps_done, double) {
    nlohmann::json meta{{"steps", steps_done}, {"seed", options.seed}, {"batch_size", batch}, {"lr", options.lr},
                        {"training_clips", train.size()}, {"data", options.data},
                        {"mirror", mirror_policy_name(options.mirror)}};
    evaluator->eval();
    save_evaluator(options.out, evaluator, meta.dump());
    evaluator->train();
  };
  TrainingLoop loop;
  loop.label = "evaluator";
  loop.unit = "pairs";
  loop.schedule = LrSchedule{options.lr, options.warmup, options.steps};
  loop.last_step = options.steps;
  loop.batch_size = batch;
  loop.checkpoint_every = options.save_every;
  loop.max_minutes = options.max_minutes;
  loop.clip_grad_norm = 1.0;
  loop.show = !options.quiet;
  TrainingHooks hooks;
  hooks.step = [&](int64_t) {
    std::vector<at::Tensor> features;
    std::vector<std::string> captions;
    for (int64_t b = 0; b < batch; ++b) {
      if (cursor == order.size()) {
        std::shuffle(order.begin(), order.end(), rng);
        cursor = 0;
      }
      auto sample = make_pair_sample(train.clip(order[cursor++]), rng, augment);
      features.push_back(drop_contacts(sample.features));
      captions.push_back(sample.caption);
    }
    auto [x, lengths] = evaluator->pad_batch(features);
    auto loss = evaluator->contrastive_loss(evaluator->encode_text(captions), evaluator->encode_motion(x, lengths),
                                            same_caption_mask(captions));
    return StepLoss{loss, {{"loss", loss.item<double>()}}};
  };
  hooks.save = save;
  const auto group = ProcessGroup::connect(DistOptions{});  // one process: the collectives are identities
  GradientReducer reducer(group, evaluator->parameters());
  const TrainingLoopResult done = run_training_loop(loop, 0, 0.0, *group, optimizer, reducer, hooks);
  evaluator->eval();
  EvaluatorTrainResult result;
  result.steps = done.steps_done;
  result.final_loss = done.last_loss;

  const auto test = load_eval_clips(options.data, "test", options.max_frames);
  result.test_clips = static_cast<int64_t>(test.size());
  if (test.size() >= 3) {
    std::mt19937_64 eval_rng(options.seed);
    result.test_top = r_precision(evaluator->embed_texts(test.captions), evaluator->embed_motions(test.features),
                                  std::min<int64_t>(32, static_cast<int64_t>(test.size())), eval_rng);
  }
  result.seconds = done.seconds;
  return result;
}

}  // namespace hitmm
