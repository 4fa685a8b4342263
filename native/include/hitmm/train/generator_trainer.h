// `hitmm train tmt|trt|length`: the generator's stages, on token dumps of a trained tokenizer.
//
// All stages read and write one model folder (model_dir.h):
//   tmt     needs tokenizer.ckpt; trains the built-in text encoder (vocabulary from the training
//           captions) jointly with the TMT: writes text_encoder.pt and tmt.ckpt.
//   trt     needs tokenizer.ckpt and text_encoder.pt (frozen); writes trt.ckpt.
//   length  needs tokenizer.ckpt and text_encoder.pt (frozen); trains the length estimator and the
//           placement estimator together: writes length.ckpt and placement.ckpt.
// Each keeps <stage>.state (weights, optimizer, step, generator; atomic) for exact resume: a run
// stopped and resumed ends with the same weights as an uninterrupted one. When every stage file
// is present, manifest.json is (re)written, so the folder is a loadable model.
// Data-parallel (dist.world_size > 1): every rank draws the masks, layers and condition dropout of
// the whole batch and runs its share of the rows; each rank's loss is its share of the batch's
// loss, the gradients are summed; rank 0 alone writes files. A run may resume with another number
// of ranks.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/data/augment.h"
#include "hitmm/train/distributed.h"

namespace hitmm {

enum class GeneratorStage { tmt, trt, length };
GeneratorStage parse_generator_stage(const std::string& name);  // "tmt" | "trt" | "length"
std::string stage_name(GeneratorStage stage);

struct GeneratorTrainOptions {
  GeneratorStage stage = GeneratorStage::tmt;
  std::string config = "default";   // tmt / trt: paper, default or a config JSON file
  std::vector<std::string> data;    // InterHuman-format folders (train splits merged)
  std::string model_dir;            // the model folder (input tokenizer, output stages)
  int64_t steps = 10000;
  int64_t batch_size = 64;
  double lr = 2e-4;
  int64_t warmup = 500;
  double weight_decay = 0.01;
  uint64_t seed = 1;
  int64_t checkpoint_every = 500;
  int64_t stop_after = -1;
  double max_minutes = -1;          // stop (with a checkpoint) after this training wall time,
                                    // resumed runs included
  bool resume = false;
  bool quiet = false;
  int64_t max_frames = 301;         // clips are cut to their first max_frames frames
  bool step_unroll = false;         // tmt: a second pass on the remasked first-pass predictions
                                    // (tau + 1/12, one inference iteration); twice the cost
  int64_t crop_tokens = 40;         // tmt / trt: random windows of at most this many tokens per person
  double region_masks = 0.0;        // tmt: share of samples masked only inside a time region, as
                                    // editing masks them (masking.h region_prob)
  double reaction_masks = 0.0;      // tmt: share of samples masking one person's whole timeline,
                                    // as a reaction does (masking.h reaction_prob)
  double splice_masks = 0.0;        // tmt: share of samples spliced after or before another
                                    // sample's tokens, masked in their own part (transition_splice.h)
  double partner_swaps = 0.0;       // tmt: share of samples whose other person comes from another
                                    // sample, one person's stretch masked (transition_splice.h)
  MirrorPolicy mirror = MirrorPolicy::sided;  // which clips are also trained mirrored (augment.h)
  std::string recipe_note;          // free text kept in the manifest's recipe
  std::string text_config;          // tmt: a TextEncoderConfig JSON file (empty: the default sizes)
  std::string init_from;            // a model folder whose files of this stage are the starting
                                    // weights (and architecture); empty: fresh weights
  bool freeze_text = false;         // tmt with init_from: keep its text encoder as loaded, so the
                                    // other stages trained on that encoder stay valid
  DistOptions dist;                 // data-parallel ranks (train/distributed.h); one process by default

  void validate() const;            // InvalidArgument naming the option
};

struct GeneratorTrainResult {
  int64_t steps_done = 0;
  bool finished = false;
  double seconds = 0.0;             // training wall time, resumed runs included
  double sequences_per_second = 0.0;
  double last_loss = 0.0;           // mean of the last 50 steps
};

GeneratorTrainResult train_generator_stage(const GeneratorTrainOptions& options);

}  // namespace hitmm
