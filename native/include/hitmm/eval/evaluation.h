// `hitmm eval`: the generator graded by the evaluator on a test split, laid out like the paper's
// Table II, with the ground truth graded the same way, the physical metrics beside both, and an
// editing table (prefix / in-between / suffix) like the paper's Table VIII.
//
// Protocol (InterGen's, reference numbers in ../shared/docs): every test clip (its first caption,
// its first max_frames frames) is generated once per repetition with the clip's length and a seed
// of (seed, repetition, clip); each repetition gives R-precision top-1/2/3 in shuffled batches of
// batch_size, FID against the ground truth's embeddings, MM Dist, Diversity (diversity_pairs
// random pairs) and MModality; each figure is the mean of the repetitions +- 1.96 std / sqrt(n).
//   Ground truth: the same figures on the clips themselves (batches reshuffled per repetition);
//     its FID is that of a bootstrap resample of the ground truth against the whole, i.e. the
//     noise floor of the measure on a test set of this size.
//   Tokenizer reconstruction: the clips through the model's tokenizer and back, no generation:
//     the ceiling its tokens set for the generator (rows: ground truth, reconstruction, hitmm).
//   MModality: mm_generations generations of each of the first mm_texts captions, made once; each
//     repetition draws mm_pairs new pairs per caption.
//   Editing: for the first edit_clips clips of at least 60 frames, the region (prefix = frames
//     [0, 25%), in-between = [25%, 75%), suffix = [75%, 100%)) is regenerated from the clip's own
//     caption (persons = both) and the result graded as above against the ground truth; seams:
//     the mean jerk of the frames whose jerk window straddles a region border, divided by the mean
//     jerk inside the region (about 1 when a seam is as smooth as the motion around it), beside
//     the same ratio of the ground truth.
//   Interaction accuracy (hitmm/data/interaction_accuracy.h): every row's motions against the
//     data's clip, per kind (kinds.tsv of each data folder), the contact kinds' specs derived
//     from the data folders' contacts.tsv; the ground truth is graded against itself.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hitmm/data/interaction_accuracy.h"
#include "hitmm/eval/metrics.h"
#include "hitmm/eval/physical_metrics.h"
#include "hitmm/sample/mask_sampler.h"

namespace hitmm {

struct EvaluationOptions {
  std::string model_dir;            // the generator; empty = the default model
  std::string evaluator;            // empty = <model dir>/evaluator.ckpt
  std::vector<std::string> data;    // InterHuman-format roots
  std::string split = "test";
  int64_t batch_size = 32;          // R-precision batch (96 on InterHuman)
  int64_t repetitions = 20;
  int64_t max_clips = -1;           // -1: every clip of the split
  int64_t max_frames = 300;
  int64_t diversity_pairs = 300;
  int64_t mm_texts = 100;           // 0: no MModality
  int64_t mm_generations = 30;
  int64_t mm_pairs = 10;
  int64_t edit_clips = 100;         // 0: no editing table
  int64_t edit_repetitions = 20;
  int64_t edit_accuracy_clips = 32;  // clips for the edit-accuracy table (0: none)
  int64_t sequence_clips = 32;       // clips for the sequences table (0: none)
  uint64_t seed = 0;
  SamplingOptions sampling;
  bool refine = true;               // generations and edits with the contact refinement
  bool wordnet = true;              // unknown words of the captions read through WordNet

  void validate() const;            // InvalidArgument naming the field and its range
};

struct MetricsRow {
  std::string name;
  MeanCi top1, top2, top3, fid, mm_dist, diversity;
  bool has_mmodality = false;
  MeanCi mmodality;
  PhysicalMetrics physics;          // mean over clips (and repetitions)
  std::vector<KindAccuracy> accuracy;  // per kind, over clips (and repetitions); against the data's clip
};

struct EditRow {
  std::string task;                 // prefix | in-between | suffix
  double from = 0.0, to = 0.0;      // the region as fractions of the clip
  MeanCi top3, fid, mm_dist, diversity;
  MeanCi seam_jerk_ratio;
  double ground_truth_seam_ratio = 0.0;
  int64_t clips = 0;
};

// One row of the edit-accuracy table (evaluation_edit_accuracy.cpp): regions regenerated with the
// caption of a clip of another kind (both persons, person 1 alone or person 2 alone), or person 2's reaction
// regenerated over the whole clip from the clip's own caption while person 1 is kept.
struct EditAccuracyRow {
  std::string persons;           // "both" | "first" | "second" | "reaction"
  std::string where;             // "start" | "middle" | "end" | "whole"
  double seconds = 0.0;          // region length; the clip's for reactions
  int64_t clips = 0;
  double top3 = 0.0;             // the evaluator's R-precision top 3 of the region vs the new text
  double whole_top3 = 0.0;       // the same texts generated whole, the region's length (reactions: the data)
  int64_t contact_clips = 0;     // clips whose new text is of a contact kind
  double contact_rate = 0.0;     // its defining contact inside the region
  double whole_contact_rate = 0.0;  // in the whole generations (reactions: in the data)
  int64_t action_gradings = 0;   // edited persons whose new kind has a defining action (action_specs.h)
  double action_rate = 0.0;      // of them doing it inside the region
  double whole_action_rate = 0.0;   // the same roles in the whole generations (reactions: the data's person 2)
  double seam_jerk_ratio = 0.0;  // mean over clips (1 = no seam)
  double pelvis_error_cm = 0.0;  // reactions: median pelvis-distance error against the data
  bool outside_unchanged = true; // every frame outside the region equals the input's
};

// The sequences table (evaluation_sequences.cpp): two-prompt sequences, a clip of another kind's
// caption and then the test clip's caption, the second segment graded against its caption beside
// a single generation of that caption at the same length.
struct SequenceRow {
  int64_t clips = 0;
  double top3 = 0.0, single_top3 = 0.0;      // the second segment's / the single generation's
  int64_t contact_clips = 0;
  double contact_rate = 0.0, single_contact_rate = 0.0;
  double seam_jerk_ratio = 0.0;              // at the segment border (1 = no seam)
  double ground_truth_seam_ratio = 0.0;      // the data's at the same frame of its clips
};

struct EvaluationReport {
  std::string model;
  std::string evaluator;
  std::string split = "test";  // the split the clips were taken from
  SamplingOptions sampling;    // what the generations were sampled with
  bool refine = true;          // with the contact refinement
  bool wordnet = true;         // unknown words read through WordNet
  int64_t clips = 0;
  int64_t batch_size = 0;
  int64_t repetitions = 0;
  std::vector<MetricsRow> rows;     // ground truth, reconstruction, its two ablations, hitmm
  std::vector<EditRow> edits;
  std::vector<EditAccuracyRow> edit_accuracy;
  std::vector<SequenceRow> sequences;  // one row, or none
  double seconds = 0.0;

  std::string to_json() const;
  std::string to_markdown() const;  // Table II layout, then physical metrics, then editing
};

using EvaluationLog = std::function<void(const std::string&)>;
EvaluationReport evaluate(const EvaluationOptions& options, const EvaluationLog& log = {});

}  // namespace hitmm
