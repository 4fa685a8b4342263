#include "hitmm/eval/evaluation.h"

#include <torch/torch.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <algorithm>
#include <random>

#include "hitmm/eval/evaluator.h"
#include "hitmm/eval/evaluator_trainer.h"
#include "hitmm/core/errors.h"
#include "hitmm/model/crossover.h"
#include "hitmm/motion/features.h"
#include "hitmm/motion/root_relative.h"
#include "hitmm/tokenizer/motion_tokenizer.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"
#include "hitmm/sample/residual_sampler.h"
#include "hitmm/tokenizer/quantizer.h"

namespace hitmm {

namespace {

struct EditTask {
  const char* name;
  double from, to;
};
constexpr EditTask edit_tasks[] = {{"prefix", 0.0, 0.25}, {"in-between", 0.25, 0.75}, {"suffix", 0.75, 1.0}};
constexpr int64_t min_edit_frames = 60;

void check_at_least(int64_t value, int64_t lo, const char* field) {
  if (value < lo) {
    throw InvalidArgument(std::string(field) + " = " + std::to_string(value) + " must be >= " + std::to_string(lo));
  }
}

uint64_t clip_seed(uint64_t seed, int64_t repetition, size_t clip) {
  return seed * 1000003ULL + static_cast<uint64_t>(repetition) * 100003ULL + clip;
}

// Per-frame jerk magnitude, mean over persons and joints: joints [2, T, 22, 3] -> [T - 3];
// entry t covers frames t .. t + 3.
at::Tensor frame_jerk(const at::Tensor& joints) {
  return joints.diff(1, 1).diff(1, 1).diff(1, 1).norm(2, 3).mean(std::vector<int64_t>{0, 2}).to(torch::kDouble);
}

// Jerk of the windows straddling the region's inner borders / jerk of the windows inside it.
double seam_ratio(const at::Tensor& joints, int64_t start, int64_t end) {
  auto jerk = frame_jerk(joints);
  const int64_t n = jerk.size(0);
  double seam = 0.0;
  int64_t seam_count = 0;
  for (int64_t border : {start, end}) {
    if (border <= 0 || border >= joints.size(1)) continue;  // not an inner border
    for (int64_t t = std::max<int64_t>(0, border - 3); t <= std::min(n - 1, border - 1); ++t) {
      seam += jerk[t].item<double>();
      ++seam_count;
    }
  }
  const int64_t lo = start, hi = std::min(n, end - 3);  // windows wholly inside [start, end)
  if (seam_count == 0 || hi <= lo) return 1.0;
  const double inside = jerk.slice(0, lo, hi).mean().item<double>();
  return inside > 0 ? (seam / seam_count) / inside : 1.0;
}

struct Graded {
  std::array<double, 3> top{};
  double fid = 0, mm_dist = 0, diversity = 0;
};

Graded grade(const at::Tensor& text, const at::Tensor& motion, const at::Tensor& reference,
             const EvaluationOptions& o, std::mt19937_64& rng) {
  Graded g;
  g.top = r_precision(text, motion, std::min<int64_t>(o.batch_size, text.size(0)), rng);
  g.fid = fid(reference, motion);
  g.mm_dist = mm_dist(text, motion);
  g.diversity = diversity(motion, o.diversity_pairs, rng);
  return g;
}

struct Series {
  std::vector<double> top1, top2, top3, fid, mm, div, mmod, seam;
  void add(const Graded& g) {
    top1.push_back(g.top[0]);
    top2.push_back(g.top[1]);
    top3.push_back(g.top[2]);
    fid.push_back(g.fid);
    mm.push_back(g.mm_dist);
    div.push_back(g.diversity);
  }
  void fill(MetricsRow& row) const {
    row.top1 = mean_ci(top1);
    row.top2 = mean_ci(top2);
    row.top3 = mean_ci(top3);
    row.fid = mean_ci(fid);
    row.mm_dist = mean_ci(mm);
    row.diversity = mean_ci(div);
    if (!mmod.empty()) {
      row.has_mmodality = true;
      row.mmodality = mean_ci(mmod);
    }
  }
};

struct Decoded {
  at::Tensor features;  // evaluator features [T-1, 516]
  at::Tensor joints;    // [2, T, 22, 3]
};

// The rows graded from motions made once per clip, not once per repetition, in report order.
enum FixedRow : size_t { reconstruction, estimated_placement, trt_residuals, n_fixed_rows };
constexpr const char* fixed_row_names[n_fixed_rows] = {
    "Tokenizer reconstruction", "Reconstruction, estimated placement", "Data's base layer, TRT's residual layers"};

// A clip through the model's tokenizer and back (no generation): the ceiling the tokens set.
// Graded like a generated interaction: decoded joints and rotations -> evaluator features.
// Two ablations split what generation costs: `estimated_placement` starts person 2 where the
// model's placement estimator puts it from the caption and the decoded first frames, as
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
    auto back = from_space(m.normalizer.denormalize(local), tokenizer->config().feature_space(), starts.to(torch::kFloat))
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
  const auto offset = placement->forward(cond, local.select(1, 0).unsqueeze(0))[0];  // [1, 2, 262] -> [2]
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

at::Tensor bootstrap(const at::Tensor& x, std::mt19937_64& rng) {
  std::uniform_int_distribution<int64_t> pick(0, x.size(0) - 1);
  std::vector<int64_t> index(x.size(0));
  for (auto& i : index) i = pick(rng);
  return x.index_select(0, torch::tensor(index));
}

}  // namespace

void EvaluationOptions::validate() const {
  if (data.empty()) throw InvalidArgument("data: at least one dataset folder is required");
  if (batch_size < 3) throw InvalidArgument("batch_size = " + std::to_string(batch_size) + " must be >= 3");
  check_at_least(repetitions, 1, "repetitions");
  if (max_clips != -1) check_at_least(max_clips, 3, "max_clips");
  check_at_least(max_frames, 16, "max_frames");
  check_at_least(diversity_pairs, 1, "diversity_pairs");
  check_at_least(mm_texts, 0, "mm_texts");
  if (mm_texts > 0) {
    check_at_least(mm_generations, 2, "mm_generations");
    if (mm_generations > max_variations) {
      throw InvalidArgument("mm_generations = " + std::to_string(mm_generations) + " must be <= " +
                            std::to_string(max_variations));
    }
    check_at_least(mm_pairs, 1, "mm_pairs");
  }
  check_at_least(edit_clips, 0, "edit_clips");
  check_at_least(edit_repetitions, 1, "edit_repetitions");
}

EvaluationReport evaluate(const EvaluationOptions& o, const EvaluationLog& log) {
  o.validate();
  const auto started = std::chrono::steady_clock::now();
  const auto say = [&](const std::string& line) {
    if (log) log(line);
  };
  const std::string model_dir = o.model_dir.empty() ? default_model_dir() : o.model_dir;
  const std::string evaluator_path =
      o.evaluator.empty() ? (std::filesystem::path(model_dir) / "evaluator.ckpt").string() : o.evaluator;
  auto evaluator = load_evaluator(evaluator_path);
  const auto pipeline = Pipeline::load(model_dir);
  const int64_t max_frames = std::min(o.max_frames, pipeline.max_frames());

  auto clips = load_eval_clips(o.data, o.split, max_frames, o.max_clips);
  std::vector<size_t> usable;
  for (size_t i = 0; i < clips.size(); ++i)
    if (clips.frames[i] >= pipeline.min_frames()) usable.push_back(i);
  if (usable.size() < 3) throw InvalidArgument("the " + o.split + " split has fewer than 3 clips this model can make");
  say("evaluating " + std::to_string(usable.size()) + " clips of the " + o.split + " split");

  std::vector<std::string> captions;
  std::vector<at::Tensor> gt_features;
  for (size_t i : usable) {
    captions.push_back(clips.captions[i]);
    gt_features.push_back(clips.features[i]);
  }
  const auto text = evaluator->embed_texts(captions);    // [N, E]
  const auto gt = evaluator->embed_motions(gt_features); // [N, E]

  EvaluationReport report;
  report.model = model_dir;
  report.evaluator = evaluator_path;
  report.split = o.split;
  report.sampling = o.sampling;
  report.clips = static_cast<int64_t>(usable.size());
  report.batch_size = std::min<int64_t>(o.batch_size, report.clips);
  report.repetitions = o.repetitions;

  std::mt19937_64 rng(o.seed);
  MetricsRow gt_row{"Ground Truth"}, model_row{"hitmm"};
  Series gt_series, model_series;
  std::vector<PhysicalMetrics> gt_physics, model_physics;
  std::array<Series, n_fixed_rows> fixed_series;
  std::array<std::vector<PhysicalMetrics>, n_fixed_rows> fixed_physics;
  std::array<std::vector<at::Tensor>, n_fixed_rows> fixed_features;
  {
    torch::NoGradGuard no_grad;
    for (size_t i : usable) {
      gt_physics.push_back(measure_physics(clips.joints[i], pipeline.fps()));
      const auto made = reconstruct(pipeline.model(), clips.joints[i], clips.rotations[i], clips.captions[i],
                                    o.sampling, clip_seed(o.seed + 3, 0, i));
      for (size_t f = 0; f < n_fixed_rows; ++f) {
        fixed_features[f].push_back(made[f].features);
        fixed_physics[f].push_back(measure_physics(made[f].joints, pipeline.fps()));
      }
    }
  }
  std::array<at::Tensor, n_fixed_rows> fixed;  // [N, E] each
  for (size_t f = 0; f < n_fixed_rows; ++f) fixed[f] = evaluator->embed_motions(fixed_features[f]);

  for (int64_t r = 0; r < o.repetitions; ++r) {
    Graded g = grade(text, gt, gt, o, rng);
    g.fid = fid(gt, bootstrap(gt, rng));
    gt_series.add(g);
    for (size_t f = 0; f < n_fixed_rows; ++f) fixed_series[f].add(grade(text, fixed[f], gt, o, rng));

    std::vector<at::Tensor> features;
    for (size_t k = 0; k < usable.size(); ++k) {
      const size_t i = usable[k];
      GenerateOptions go;
      go.text = clips.captions[i];
      go.frames = clips.frames[i];
      go.seed = clip_seed(o.seed, r, i);
      go.sampling = o.sampling;
      const auto made = pipeline.generate(go).interactions.front();
      features.push_back(evaluator_features(made.joints, made.rotations));
      model_physics.push_back(measure_physics(made.joints, made.fps));
    }
    model_series.add(grade(text, evaluator->embed_motions(features), gt, o, rng));
    say("repetition " + std::to_string(r + 1) + "/" + std::to_string(o.repetitions) + ": top-3 " +
        std::to_string(model_series.top3.back()) + " (ground truth " + std::to_string(gt_series.top3.back()) +
        "), FID " + std::to_string(model_series.fid.back()));
  }

  const int64_t mm_texts = std::min<int64_t>(o.mm_texts, static_cast<int64_t>(usable.size()));
  if (mm_texts > 0) {
    std::vector<at::Tensor> groups;
    for (int64_t k = 0; k < mm_texts; ++k) {
      const size_t i = usable[k];
      GenerateOptions go;
      go.text = clips.captions[i];
      go.frames = clips.frames[i];
      go.seed = clip_seed(o.seed + 1, 0, i);
      go.variations = o.mm_generations;
      go.sampling = o.sampling;
      std::vector<at::Tensor> features;
      for (const auto& made : pipeline.generate(go).interactions)
        features.push_back(evaluator_features(made.joints, made.rotations));
      groups.push_back(evaluator->embed_motions(features));  // [G, E]
    }
    const auto stacked = torch::stack(groups);  // [K, G, E]
    for (int64_t r = 0; r < o.repetitions; ++r) model_series.mmod.push_back(mmodality(stacked, o.mm_pairs, rng));
    say("MModality over " + std::to_string(mm_texts) + " captions x " + std::to_string(o.mm_generations) +
        " generations");
  }
  gt_series.fill(gt_row);
  model_series.fill(model_row);
  gt_row.physics = mean_physics(gt_physics);
  model_row.physics = mean_physics(model_physics);
  report.rows = {gt_row};
  for (size_t f = 0; f < n_fixed_rows; ++f) {
    MetricsRow row{fixed_row_names[f]};
    fixed_series[f].fill(row);
    row.physics = mean_physics(fixed_physics[f]);
    report.rows.push_back(row);
  }
  report.rows.push_back(model_row);

  std::vector<size_t> editable;      // clip indices
  std::vector<int64_t> rows;         // their rows among the usable clips (of text)
  std::vector<Interaction> sources;  // the clips as the Pipeline edits them, made once
  for (size_t k = 0; k < usable.size() && static_cast<int64_t>(editable.size()) < o.edit_clips; ++k) {
    const size_t i = usable[k];
    if (clips.frames[i] < min_edit_frames) continue;
    editable.push_back(i);
    rows.push_back(static_cast<int64_t>(k));
    sources.push_back(Interaction::from_joints(clips.joints[i], clips.captions[i], -1, pipeline.fps()));
  }
  if (editable.size() >= 3) {
    const auto index = torch::tensor(rows);
    const auto edit_text = text.index_select(0, index);  // [N_edit, E]
    for (const auto& task : edit_tasks) {
      EditRow row;
      row.task = task.name;
      row.from = task.from;
      row.to = task.to;
      row.clips = static_cast<int64_t>(editable.size());
      Series series;
      std::vector<double> gt_seams;
      for (int64_t r = 0; r < o.edit_repetitions; ++r) {
        std::vector<at::Tensor> features;
        for (size_t e = 0; e < editable.size(); ++e) {
          const size_t i = editable[e];
          const int64_t t = clips.frames[i];
          EditOptions eo;
          eo.text = clips.captions[i];
          eo.start = static_cast<int64_t>(std::llround(task.from * t));
          eo.end = static_cast<int64_t>(std::llround(task.to * t));
          eo.seed = clip_seed(o.seed + 2, r, i);
          eo.sampling = o.sampling;
          const auto edited = pipeline.edit(sources[e], eo).interactions.front();
          features.push_back(evaluator_features(edited.joints, edited.rotations));
          series.seam.push_back(seam_ratio(edited.joints, eo.start, eo.end));
          if (r == 0) gt_seams.push_back(seam_ratio(clips.joints[i], eo.start, eo.end));
        }
        series.add(grade(edit_text, evaluator->embed_motions(features), gt, o, rng));
      }
      row.top3 = mean_ci(series.top3);
      row.fid = mean_ci(series.fid);
      row.mm_dist = mean_ci(series.mm);
      row.diversity = mean_ci(series.div);
      row.seam_jerk_ratio = mean_ci(series.seam);
      row.ground_truth_seam_ratio = mean_ci(gt_seams).mean;
      report.edits.push_back(row);
      say(std::string("editing ") + task.name + ": top-3 " + std::to_string(row.top3.mean) + ", seam jerk ratio " +
          std::to_string(row.seam_jerk_ratio.mean));
    }
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace hitmm
