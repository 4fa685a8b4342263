// The phases of evaluate() (hitmm/eval/evaluation.h), private to the eval layer, in order:
//   set_up                  the evaluator, the Pipeline, the usable clips, their embeddings, kinds
//                           and the contact specs of the data
//   make_fixed_motions      the rows made once per clip (reconstruction and its two ablations)
//   run_repetitions         per repetition: the ground truth and the fixed rows graded, the
//                           clips generated and graded (the random batches in that order)
//   measure_mmodality       generations per caption, pairs drawn per repetition
//   grade_edits             the editing table
#pragma once
#include <array>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "hitmm/data/action_specs.h"
#include "hitmm/data/interaction_accuracy.h"
#include "hitmm/eval/evaluation.h"
#include "hitmm/eval/evaluator.h"
#include "hitmm/eval/evaluator_trainer.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"

namespace hitmm::evaluation {

using Say = std::function<void(const std::string&)>;

uint64_t clip_seed(uint64_t seed, int64_t repetition, size_t clip);

struct Graded {
  std::array<double, 3> top{};
  double fid = 0, mm_dist = 0, diversity = 0;
};
Graded grade(const at::Tensor& text, const at::Tensor& motion, const at::Tensor& reference,
             const EvaluationOptions& o, std::mt19937_64& rng);

// One figure per repetition for each column of a row.
struct Series {
  std::vector<double> top1, top2, top3, fid, mm, div, mmod, seam;
  void add(const Graded& g);
  void fill(MetricsRow& row) const;
};

struct Setup {
  explicit Setup(Pipeline p) : pipeline(std::move(p)) {}
  std::string model_dir, evaluator_path;
  mutable Evaluator evaluator{nullptr};  // embedding runs the (stateless) module
  Pipeline pipeline;
  EvalClips clips;
  std::vector<size_t> usable;                      // clip indices the model can make
  at::Tensor text, gt;                             // [N, E] embeddings of the usable clips
  std::vector<std::string> kinds;                  // per usable clip
  std::map<std::string, KindContactSpec> specs;    // contact kinds of the data
  std::map<std::string, KindActionSpecs> actions;  // each kind's persons' defining actions
  const KindContactSpec* spec(size_t k) const;     // of usable clip k; null when none
  const KindActionSpecs* action(size_t k) const;   // of usable clip k; null when none
};
Setup set_up(const EvaluationOptions& o, const Say& say);

// The rows graded from motions made once per clip, not once per repetition, in report order.
enum FixedRow : size_t { reconstruction, estimated_placement, trt_residuals, n_fixed_rows };
extern const char* const fixed_row_names[n_fixed_rows];

struct Decoded {
  at::Tensor features;  // evaluator features [T-1, 516]
  at::Tensor joints;    // [2, T, 22, 3]
};
// A clip through the model's tokenizer and back, and its two ablations (evaluation.h).
std::array<Decoded, n_fixed_rows> reconstruct(const GeneratorModel& m, const at::Tensor& joints,
                                              const at::Tensor& rotations, const std::string& caption,
                                              const SamplingOptions& sampling, uint64_t seed);

// Everything graded per clip that does not change between repetitions.
struct FixedMotions {
  std::array<at::Tensor, n_fixed_rows> embeddings;               // [N, E] each
  std::array<std::vector<PhysicalMetrics>, n_fixed_rows> physics;
  std::array<std::vector<ClipAccuracy>, n_fixed_rows> accuracy;
  std::vector<PhysicalMetrics> gt_physics;
  std::vector<ClipAccuracy> gt_accuracy;
};
FixedMotions make_fixed_motions(const Setup& s, const EvaluationOptions& o);

struct RepetitionSeries {
  Series gt, model;
  std::array<Series, n_fixed_rows> fixed;
  std::vector<PhysicalMetrics> model_physics;
  std::vector<ClipAccuracy> model_accuracy;
};
RepetitionSeries run_repetitions(const Setup& s, const FixedMotions& fixed, const EvaluationOptions& o,
                                 std::mt19937_64& rng, const Say& say);
// Appends the repetitions' MModality to `model` (nothing when mm_texts is 0).
void measure_mmodality(const Setup& s, const EvaluationOptions& o, Series& model, std::mt19937_64& rng,
                       const Say& say);
// The usable clip after usable clip k (cyclically) whose kind differs from k's; k when every clip
// is of k's kind. The edit-accuracy and sequences tables take its caption as the new text.
size_t next_of_another_kind(const Setup& s, size_t k);
// Jerk of the windows straddling [start, end)'s inner borders / jerk of the windows inside it;
// joints [2, T, 22, 3]. 1 when there is no inner border.
double seam_ratio(const at::Tensor& joints, int64_t start, int64_t end);
std::vector<EditRow> grade_edits(const Setup& s, const EvaluationOptions& o, std::mt19937_64& rng, const Say& say);
std::vector<SequenceRow> grade_sequences(const Setup& s, const EvaluationOptions& o, std::mt19937_64& rng,
                                         const Say& say);
std::vector<EditAccuracyRow> grade_edit_accuracy(const Setup& s, const EvaluationOptions& o, std::mt19937_64& rng,
                                                 const Say& say);

}  // namespace hitmm::evaluation
