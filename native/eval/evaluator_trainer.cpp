#include "hitmm/eval/evaluator_trainer.h"

#include <torch/torch.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>

#include "hitmm/data/augment.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/eval/metrics.h"
#include "hitmm/motion/errors.h"

namespace hitmm {

namespace {

constexpr double pi = 3.14159265358979323846;

double learning_rate(const EvaluatorTrainOptions& o, int64_t step) {
  if (step < o.warmup) return o.lr * static_cast<double>(step + 1) / static_cast<double>(o.warmup);
  const double t = static_cast<double>(step - o.warmup) / static_cast<double>(std::max<int64_t>(1, o.steps - o.warmup));
  return o.lr * (0.05 + 0.95 * 0.5 * (1.0 + std::cos(pi * std::min(1.0, t))));
}

InterHumanDataset load_split(const std::vector<std::string>& roots, const std::string& split) {
  InterHumanDataset all;
  bool first = true;
  for (const auto& root : roots) {
    DatasetOptions o;
    o.root = root;
    o.split = split;
    auto part = InterHumanDataset::load(o);
    if (first) {
      all = std::move(part);
      first = false;
    } else {
      all.append(part);
    }
  }
  return all;
}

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
    const auto dataset = load_split({root}, split);
    for (const auto& clip : dataset.clips()) {
      if (max_clips >= 0 && static_cast<int64_t>(clips.size()) >= max_clips) break;
      const int64_t t = std::min(clip.n_frames(), max_frames);
      auto joints = clip.joints.slice(1, 0, t).contiguous(), rotations = clip.rotations.slice(1, 0, t).contiguous();
      clips.ids.push_back(clip.id);
      clips.roots.push_back(root);
      clips.captions.push_back(clip.captions.front());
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
  const auto start_time = std::chrono::steady_clock::now();
  const auto train = load_split(options.data, "train");
  if (train.size() < 2) throw InvalidArgument("data: the training split needs at least 2 clips");

  std::vector<std::string> all_captions;
  std::vector<at::Tensor> plain;
  for (const auto& clip : train.clips()) {
    for (const auto& c : clip.captions) {
      all_captions.push_back(c);
      all_captions.push_back(mirror_caption(c));
    }
    plain.push_back(evaluator_features(clip.joints.slice(1, 0, options.max_frames),
                                       clip.rotations.slice(1, 0, options.max_frames)));
  }
  auto normalizer = Normalizer::fit(torch::cat(plain, 0));
  plain.clear();

  torch::manual_seed(options.seed);
  Evaluator evaluator(options.config, Vocabulary::build(all_captions), normalizer);
  evaluator->train();
  torch::optim::AdamW optimizer(evaluator->parameters(), torch::optim::AdamWOptions(options.lr).weight_decay(0.01));
  std::mt19937_64 rng(options.seed);
  AugmentOptions augment;
  augment.max_frames = options.max_frames;
  augment.swap_probability = 0.0;               // the captions name who is first
  std::vector<size_t> order(train.size());
  std::iota(order.begin(), order.end(), 0);
  size_t cursor = order.size();

  EvaluatorTrainResult result;
  std::deque<double> recent;
  const int64_t batch = std::min<int64_t>(options.batch_size, static_cast<int64_t>(train.size()));
  auto save = [&](int64_t step) {
    nlohmann::json meta{{"steps", step}, {"seed", options.seed}, {"batch_size", batch}, {"lr", options.lr},
                        {"training_clips", train.size()}, {"data", options.data}};
    evaluator->eval();
    save_evaluator(options.out, evaluator, meta.dump());
    evaluator->train();
  };
  for (int64_t step = 0; step < options.steps; ++step) {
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
    for (auto& g : optimizer.param_groups()) g.options().set_lr(learning_rate(options, step));
    auto [x, lengths] = evaluator->pad_batch(features);
    auto loss = evaluator->contrastive_loss(evaluator->encode_text(captions), evaluator->encode_motion(x, lengths),
                                            same_caption_mask(captions));
    optimizer.zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(evaluator->parameters(), 1.0);
    optimizer.step();
    recent.push_back(loss.item<double>());
    if (recent.size() > 50) recent.pop_front();
    result.steps = step + 1;
    const double minutes =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count() / 60.0;
    if (!options.quiet && (step % 50 == 0 || step + 1 == options.steps)) {
      std::fprintf(stderr, "evaluator step %lld/%lld loss %.4f lr %.2e %.1f min\n", static_cast<long long>(step + 1),
                   static_cast<long long>(options.steps), recent.back(), learning_rate(options, step), minutes);
    }
    if ((step + 1) % options.save_every == 0) save(step + 1);
    if (options.max_minutes > 0 && minutes >= options.max_minutes) break;
  }
  result.final_loss = std::accumulate(recent.begin(), recent.end(), 0.0) / static_cast<double>(recent.size());
  save(result.steps);
  evaluator->eval();

  const auto test = load_eval_clips(options.data, "test", options.max_frames);
  result.test_clips = static_cast<int64_t>(test.size());
  if (test.size() >= 3) {
    std::mt19937_64 eval_rng(options.seed);
    result.test_top = r_precision(evaluator->embed_texts(test.captions), evaluator->embed_motions(test.features),
                                  std::min<int64_t>(32, static_cast<int64_t>(test.size())), eval_rng);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace hitmm
