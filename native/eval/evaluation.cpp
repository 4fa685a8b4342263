#include "hitmm/eval/evaluation.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "evaluation_phases.h"
#include "hitmm/data/contact_specs.h"
#include "hitmm/core/errors.h"
#include "hitmm/sample/model_dir.h"

namespace hitmm {

namespace {

void check_at_least(int64_t value, int64_t lo, const char* field) {
  if (value < lo) {
    throw InvalidArgument(std::string(field) + " = " + std::to_string(value) + " must be >= " + std::to_string(lo));
  }
}

}  // namespace

namespace evaluation {

namespace {

at::Tensor bootstrap(const at::Tensor& x, std::mt19937_64& rng) {
  std::uniform_int_distribution<int64_t> pick(0, x.size(0) - 1);
  std::vector<int64_t> index(x.size(0));
  for (auto& i : index) i = pick(rng);
  return x.index_select(0, torch::tensor(index));
}

}  // namespace

uint64_t clip_seed(uint64_t seed, int64_t repetition, size_t clip) {
  return seed * 1000003ULL + static_cast<uint64_t>(repetition) * 100003ULL + clip;
}

Graded grade(const at::Tensor& text, const at::Tensor& motion, const at::Tensor& reference,
             const EvaluationOptions& o, std::mt19937_64& rng) {
  Graded g;
  g.top = r_precision(text, motion, std::min<int64_t>(o.batch_size, text.size(0)), rng);
  g.fid = fid(reference, motion);
  g.mm_dist = mm_dist(text, motion);
  g.diversity = diversity(motion, o.diversity_pairs, rng);
  return g;
}

void Series::add(const Graded& g) {
  top1.push_back(g.top[0]);
  top2.push_back(g.top[1]);
  top3.push_back(g.top[2]);
  fid.push_back(g.fid);
  mm.push_back(g.mm_dist);
  div.push_back(g.diversity);
}

void Series::fill(MetricsRow& row) const {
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

const KindContactSpec* Setup::spec(size_t k) const {
  const auto it = specs.find(kinds.at(k));
  return it == specs.end() ? nullptr : &it->second;
}

const KindActionSpecs* Setup::action(size_t k) const {
  const auto it = actions.find(kinds.at(k));
  return it == actions.end() ? nullptr : &it->second;
}

Setup set_up(const EvaluationOptions& o, const Say& say) {
  const std::string model_dir = o.model_dir.empty() ? default_model_dir() : o.model_dir;
  Setup s(Pipeline::load(model_dir));
  s.model_dir = model_dir;
  s.evaluator_path =
      o.evaluator.empty() ? (std::filesystem::path(model_dir) / "evaluator.ckpt").string() : o.evaluator;
  s.evaluator = load_evaluator(s.evaluator_path);
  s.clips = load_eval_clips(o.data, o.split, std::min(o.max_frames, s.pipeline.max_frames()), o.max_clips);
  for (size_t i = 0; i < s.clips.size(); ++i)
    if (s.clips.frames[i] >= s.pipeline.min_frames()) s.usable.push_back(i);
  if (s.usable.size() < 3) throw InvalidArgument("the " + o.split + " split has fewer than 3 clips this model can make");
  say("evaluating " + std::to_string(s.usable.size()) + " clips of the " + o.split + " split");
  std::vector<std::string> captions;
  std::vector<at::Tensor> gt_features;
  std::map<std::string, DataKinds> kinds_of_root;
  for (const auto& root : o.data) kinds_of_root[root] = read_data_kinds(root);
  for (size_t i : s.usable) {
    captions.push_back(s.clips.grading_captions[i]);
    gt_features.push_back(s.clips.features[i]);
    s.kinds.push_back(kinds_of_root.at(s.clips.roots[i]).kind(s.clips.ids[i]));
  }
  s.text = s.evaluator->embed_texts(captions);     // [N, E]
  s.gt = s.evaluator->embed_motions(gt_features);  // [N, E]
  s.specs = derive_contact_specs(o.data);
  s.actions = derive_action_specs(o.data, s.pipeline.fps());
  return s;
}

FixedMotions make_fixed_motions(const Setup& s, const EvaluationOptions& o) {
  torch::NoGradGuard no_grad;
  FixedMotions out;
  std::array<std::vector<at::Tensor>, n_fixed_rows> features;
  for (size_t k = 0; k < s.usable.size(); ++k) {
    const size_t i = s.usable[k];
    const auto& gt = s.clips.joints[i];
    out.gt_physics.push_back(measure_physics(gt, s.pipeline.fps()));
    out.gt_accuracy.push_back(grade_interaction(gt, gt, s.kinds[k], s.spec(k)));
    const auto made = reconstruct(s.pipeline.model(), gt, s.clips.rotations[i], s.clips.captions[i], o.sampling,
                                  clip_seed(o.seed + 3, 0, i));
    for (size_t f = 0; f < n_fixed_rows; ++f) {
      features[f].push_back(made[f].features);
      out.physics[f].push_back(measure_physics(made[f].joints, s.pipeline.fps()));
      out.accuracy[f].push_back(grade_interaction(made[f].joints, gt, s.kinds[k], s.spec(k)));
    }
  }
  for (size_t f = 0; f < n_fixed_rows; ++f) out.embeddings[f] = s.evaluator->embed_motions(features[f]);
  return out;
}

RepetitionSeries run_repetitions(const Setup& s, const FixedMotions& fixed, const EvaluationOptions& o,
                                 std::mt19937_64& rng, const Say& say) {
  RepetitionSeries out;
  for (int64_t r = 0; r < o.repetitions; ++r) {
    Graded g = grade(s.text, s.gt, s.gt, o, rng);
    g.fid = fid(s.gt, bootstrap(s.gt, rng));
    out.gt.add(g);
    for (size_t f = 0; f < n_fixed_rows; ++f) out.fixed[f].add(grade(s.text, fixed.embeddings[f], s.gt, o, rng));
    std::vector<at::Tensor> features;
    for (size_t k = 0; k < s.usable.size(); ++k) {
      const size_t i = s.usable[k];
      GenerateOptions go;
      go.text = s.clips.captions[i];
      go.frames = s.clips.frames[i];
      go.seed = clip_seed(o.seed, r, i);
      go.sampling = o.sampling;
      go.refine = o.refine;
      go.wordnet = o.wordnet;
      const auto made = s.pipeline.generate(go).interactions.front();
      features.push_back(evaluator_features(made.joints, made.rotations));
      out.model_physics.push_back(measure_physics(made.joints, made.fps));
      out.model_accuracy.push_back(grade_interaction(made.joints, s.clips.joints[i], s.kinds[k], s.spec(k)));
    }
    out.model.add(grade(s.text, s.evaluator->embed_motions(features), s.gt, o, rng));
    say("repetition " + std::to_string(r + 1) + "/" + std::to_string(o.repetitions) + ": top-3 " +
        std::to_string(out.model.top3.back()) + " (ground truth " + std::to_string(out.gt.top3.back()) + "), FID " +
        std::to_string(out.model.fid.back()));
  }
  return out;
}

void measure_mmodality(const Setup& s, const EvaluationOptions& o, Series& model, std::mt19937_64& rng,
                       const Say& say) {
  const int64_t mm_texts = std::min<int64_t>(o.mm_texts, static_cast<int64_t>(s.usable.size()));
  if (mm_texts <= 0) return;
  std::vector<at::Tensor> groups;
  for (int64_t k = 0; k < mm_texts; ++k) {
    const size_t i = s.usable[k];
    GenerateOptions go;
    go.text = s.clips.captions[i];
    go.frames = s.clips.frames[i];
    go.seed = clip_seed(o.seed + 1, 0, i);
    go.variations = o.mm_generations;
    go.sampling = o.sampling;
    go.refine = o.refine;
    go.wordnet = o.wordnet;
    std::vector<at::Tensor> features;
    for (const auto& made : s.pipeline.generate(go).interactions)
      features.push_back(evaluator_features(made.joints, made.rotations));
    groups.push_back(s.evaluator->embed_motions(features));  // [G, E]
  }
  const auto stacked = torch::stack(groups);  // [K, G, E]
  for (int64_t r = 0; r < o.repetitions; ++r) model.mmod.push_back(mmodality(stacked, o.mm_pairs, rng));
  say("MModality over " + std::to_string(mm_texts) + " captions x " + std::to_string(o.mm_generations) +
      " generations");
}

namespace {

MetricsRow make_row(const std::string& name, const Series& series, const std::vector<PhysicalMetrics>& physics,
                    const std::vector<ClipAccuracy>& accuracy) {
  MetricsRow row{name};
  series.fill(row);
  row.physics = mean_physics(physics);
  row.accuracy = summarize_accuracy(accuracy);
  return row;
}

}  // namespace

}  // namespace evaluation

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
  check_at_least(edit_accuracy_clips, 0, "edit_accuracy_clips");
  check_at_least(sequence_clips, 0, "sequence_clips");
}

EvaluationReport evaluate(const EvaluationOptions& o, const EvaluationLog& log) {
  using namespace evaluation;
  o.validate();
  const auto started = std::chrono::steady_clock::now();
  const Say say = [&](const std::string& line) {
    if (log) log(line);
  };
  const Setup s = set_up(o, say);
  EvaluationReport report;
  report.model = s.model_dir;
  report.evaluator = s.evaluator_path;
  report.split = o.split;
  report.sampling = o.sampling;
  report.refine = o.refine;
  report.wordnet = o.wordnet;
  report.clips = static_cast<int64_t>(s.usable.size());
  report.batch_size = std::min<int64_t>(o.batch_size, report.clips);
  report.repetitions = o.repetitions;

  std::mt19937_64 rng(o.seed);
  const FixedMotions fixed = make_fixed_motions(s, o);
  RepetitionSeries series = run_repetitions(s, fixed, o, rng, say);
  measure_mmodality(s, o, series.model, rng, say);
  report.rows = {make_row("Ground Truth", series.gt, fixed.gt_physics, fixed.gt_accuracy)};
  for (size_t f = 0; f < n_fixed_rows; ++f) {
    report.rows.push_back(make_row(fixed_row_names[f], series.fixed[f], fixed.physics[f], fixed.accuracy[f]));
  }
  report.rows.push_back(make_row("hitmm", series.model, series.model_physics, series.model_accuracy));
  report.edits = grade_edits(s, o, rng, say);
  report.edit_accuracy = grade_edit_accuracy(s, o, rng, say);
  report.sequences = grade_sequences(s, o, rng, say);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return report;
}

}  // namespace hitmm
