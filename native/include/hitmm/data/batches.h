// Batches for training, in a seeded order, prepared in the background.
//   PairBatch:   both persons, padded, with lengths: for the transformers.
//   WindowBatch: single-person windows of a fixed length: for the tokenizer.
// Batch k depends only on (seed, k), never on timing, so prefetching keeps runs reproducible.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <ATen/core/Tensor.h>

#include "hitmm/data/augment.h"
#include "hitmm/data/interhuman_dataset.h"
#include "hitmm/motion/normalizer.h"
#include "hitmm/motion/root_relative.h"

namespace hitmm {

struct PairBatch {
  at::Tensor features;   // [B, 2, L_max, 262] normalised, zero after each sample's length
  at::Tensor lengths;    // [B] int64 feature frames per sample
  at::Tensor starts;     // [B, 2, 2] each person's frame-0 pelvis X/Z, metres (root_start)
  std::vector<std::string> captions;
};

struct WindowBatch {
  at::Tensor windows;    // [rows, window, 262] normalised single-person windows (rows: see BatchOptions)
};

struct BatchOptions {
  int64_t batch_size = 32;
  int64_t window = 64;          // WindowBatch frames
  uint64_t seed = 0;
  FeatureSpace space = FeatureSpace::absolute;  // the form normalised (the normaliser's own)
  AugmentOptions augment;
  // WindowBatch: make only rows [rows_begin, rows_end) of the batch (a data-parallel rank's
  // share); each row is the one the whole batch would hold. rows_end -1: batch_size.
  int64_t rows_begin = 0;
  int64_t rows_end = -1;
};

// Batch `index` of the seeded order: an epoch is a permutation of the clips seeded by
// (seed, epoch); batches run across epoch boundaries.
PairBatch make_pair_batch(const InterHumanDataset& data, const Normalizer& normalizer,
                          const BatchOptions& options, int64_t index);
// Windows from clips with at least window + 1 frames; a random person and start per window.
WindowBatch make_window_batch(const InterHumanDataset& data, const Normalizer& normalizer,
                              const BatchOptions& options, int64_t index);

// Runs make(k) for k = first, first + 1, ... on a background thread, keeping up to `depth` ready.
template <typename Batch>
class Prefetcher {
 public:
  Prefetcher(std::function<Batch(int64_t)> make, int64_t first, size_t depth = 4);
  ~Prefetcher();
  Prefetcher(const Prefetcher&) = delete;
  Prefetcher& operator=(const Prefetcher&) = delete;
  // The next batch in order; rethrows an exception raised while making it.
  Batch next();

 private:
  void run();
  std::function<Batch(int64_t)> make_;
  int64_t next_index_;
  size_t depth_;
  std::deque<Batch> ready_;
  std::exception_ptr error_;
  bool stop_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread worker_;
};

extern template class Prefetcher<PairBatch>;
extern template class Prefetcher<WindowBatch>;

}  // namespace hitmm
