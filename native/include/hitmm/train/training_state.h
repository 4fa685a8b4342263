// A resumable training state, one file per stage, written atomically:
//   model weights and buffers, optimizer state, step, the generator's state, the stage's config,
//   the normaliser, the training wall time so far and caller metadata (data seed, data folders,
//   schedule).
// The same file layout as the stage checkpoints (hitmm/core/checked_file.h): a JSON header with
// kind, format version and a checksum, then a torch archive; a corrupted, truncated or mismatched
// file is refused with a FormatError naming the file.
#pragma once
#include <cstdint>
#include <string>

#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/optim/optimizer.h>

namespace hitmm {

struct TrainingStateInfo {
  std::string kind;             // e.g. "hitmm.train.tokenizer"
  std::string config_json;      // the stage's config
  std::string normalizer_json;  // may be empty for stages without one
  std::string metadata_json;    // a JSON object
  int64_t step = 0;             // steps completed
  double seconds = 0;           // training wall time up to `step`, summed over resumed runs
};

void save_training_state(const std::string& path, const TrainingStateInfo& info,
                         const torch::nn::Module& model, const torch::optim::Optimizer& optimizer,
                         const at::Generator& generator);

// Reads the header and strings only (to rebuild the model before loading it).
TrainingStateInfo peek_training_state(const std::string& path, const std::string& kind);
// Loads weights, optimizer state and generator state into the given objects (which must have been
// built from the same config); returns the info.
TrainingStateInfo load_training_state(const std::string& path, const std::string& kind,
                                      torch::nn::Module& model, torch::optim::Optimizer& optimizer,
                                      at::Generator& generator);

}  // namespace hitmm
