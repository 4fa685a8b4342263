// Training the evaluator (`hitmm train evaluator`): contrastive, on the training split of one or
// more InterHuman-format folders, with mirrored samples (captions mirrored with them) and random
// crops of long clips. Captions that are identical within a batch are not counted as negatives of
// each other. Linear warm-up then cosine decay of the learning rate (AdamW). Its seed is its own:
// nothing is shared with the generator's training.
//
// The evaluator is written atomically at the end and every save_every steps; a run is not
// resumable (it takes minutes): a stopped run is started again.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/data/augment.h"
#include "hitmm/eval/evaluator.h"

namespace hitmm {

struct EvaluatorTrainOptions {
  std::vector<std::string> data;  // InterHuman-format roots; their train splits are used
  std::string out;                // the evaluator file
  EvaluatorConfig config;
  int64_t steps = 4000;
  double max_minutes = 0.0;       // > 0: stop (and save) after this much wall time
  int64_t batch_size = 64;
  double lr = 1e-3;
  int64_t warmup = 200;
  int64_t save_every = 1000;
  int64_t max_frames = 300;
  uint64_t seed = 7;
  MirrorPolicy mirror = MirrorPolicy::sided;  // which clips are also trained mirrored (augment.h)
  bool quiet = false;             // no progress lines on stderr

  void validate() const;          // InvalidArgument naming the field
};

struct EvaluatorTrainResult {
  int64_t steps = 0;
  double seconds = 0.0;
  double final_loss = 0.0;            // mean over the last 50 steps
  std::array<double, 3> test_top{};   // R-precision (batch 32) of the ground truth on the test split
  int64_t test_clips = 0;
};

EvaluatorTrainResult train_evaluator(const EvaluatorTrainOptions& options);

// The test-split clips of `roots` as evaluator inputs: features of the first max_frames frames and
// the first caption of each clip.
struct EvalClips {
  std::vector<std::string> ids;
  std::vector<std::string> roots;      // the data folder of each clip
  std::vector<std::string> captions;   // what generation reads (the split's caption folder)
  // What the evaluator reads: the same, except on test_phrasing, where the held-out caption is
  // generated from and the clip's first in-template caption (annots/) graded against, since the
  // evaluator knows only the training captions' words.
  std::vector<std::string> grading_captions;
  std::vector<int64_t> frames;         // frames of each clip as used (<= max_frames)
  std::vector<at::Tensor> joints;      // [2, T, 22, 3] each
  std::vector<at::Tensor> rotations;   // [2, T, 22, 4] each
  std::vector<at::Tensor> features;    // [T - 1, 516] each
  size_t size() const { return ids.size(); }
};
EvalClips load_eval_clips(const std::vector<std::string>& roots, const std::string& split, int64_t max_frames,
                          int64_t max_clips = -1);

// The evaluator's normaliser over features [N, 516]: mean and std of each dimension, with each
// block's std (positions, velocities, rotations, per person) floored at evaluator_std_floor times
// the block's median. A dimension the training data never moves (a joint the procedural generator
// keeps still has a std near 0) would otherwise turn the millimetres that a contact refinement or
// another rig changes there into tens of std units and swamp the embedding.
constexpr double evaluator_std_floor = 0.1;
Normalizer fit_evaluator_normalizer(const at::Tensor& features);

}  // namespace hitmm
