#include "hitmm/data/batches.h"

#include <algorithm>
#include <numeric>

#include <ATen/ATen.h>

#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"

namespace hitmm {

namespace {

uint64_t mix(uint64_t a, uint64_t b) {
  uint64_t x = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E5ull + (a << 6) + (a >> 2));
  x ^= x >> 31;
  x *= 0xBF58476D1CE4E5B9ull;
  return x ^ (x >> 29);
}

// The clip index at position `position` of the endless seeded order over `items`.
size_t order_item(const std::vector<size_t>& items, uint64_t seed, int64_t position) {
  const int64_t n = static_cast<int64_t>(items.size());
  const int64_t epoch = position / n;
  std::vector<size_t> order = items;
  std::mt19937_64 rng(mix(seed, static_cast<uint64_t>(epoch)));
  std::shuffle(order.begin(), order.end(), rng);
  return order[static_cast<size_t>(position % n)];
}

std::vector<size_t> all_items(const InterHumanDataset& data) {
  std::vector<size_t> items(data.size());
  std::iota(items.begin(), items.end(), size_t{0});
  return items;
}

void check_batch_options(const BatchOptions& o) {
  if (o.batch_size < 1) throw InvalidArgument("batch_size must be >= 1");
  if (o.window < 1) throw InvalidArgument("window must be >= 1");
  if (o.augment.max_frames < 2) throw InvalidArgument("augment.max_frames must be >= 2");
  const int64_t end = o.rows_end < 0 ? o.batch_size : o.rows_end;
  if (o.rows_begin < 0 || o.rows_begin >= end || end > o.batch_size) {
    throw InvalidArgument("rows [" + std::to_string(o.rows_begin) + ", " + std::to_string(end) +
                          ") must lie within the batch [0, " + std::to_string(o.batch_size) + ")");
  }
}

}  // namespace

PairBatch make_pair_batch(const InterHumanDataset& data, const Normalizer& normalizer,
                          const BatchOptions& options, int64_t index) {
  check_batch_options(options);
  const auto items = all_items(data);
  std::vector<PairSample> samples;
  int64_t longest = 0;
  for (int64_t i = 0; i < options.batch_size; ++i) {
    const int64_t position = index * options.batch_size + i;
    std::mt19937_64 rng(mix(mix(options.seed, 0x5041ull), static_cast<uint64_t>(position)));
    samples.push_back(make_pair_sample(data.clip(order_item(items, options.seed, position)), rng,
                                       options.augment));
    longest = std::max(longest, samples.back().features.size(1));
  }
  PairBatch batch;
  batch.features = at::zeros({options.batch_size, 2, longest, n_feature_dims});
  batch.lengths = at::empty({options.batch_size}, at::kLong);
  batch.starts = at::empty({options.batch_size, 2, 2});
  for (int64_t i = 0; i < options.batch_size; ++i) {
    const auto& f = samples[static_cast<size_t>(i)].features;  // [2, L, 262]
    batch.features[i].slice(1, 0, f.size(1)).copy_(normalizer.normalize(to_space(f, options.space)));
    batch.starts[i].copy_(root_start(f));
    batch.lengths[i] = f.size(1);
    batch.captions.push_back(samples[static_cast<size_t>(i)].caption);
  }
  return batch;
}

WindowBatch make_window_batch(const InterHumanDataset& data, const Normalizer& normalizer,
                              const BatchOptions& options, int64_t index) {
  check_batch_options(options);
  std::vector<size_t> items;
  for (size_t i = 0; i < data.size(); ++i) {
    if (data.clip(i).n_frames() >= options.window + 1) items.push_back(i);
  }
  if (items.empty()) {
    throw InvalidArgument("no clip has the " + std::to_string(options.window + 1) +
                          " frames a window needs");
  }
  WindowBatch batch;
  const int64_t end = options.rows_end < 0 ? options.batch_size : options.rows_end;
  batch.windows = at::empty({end - options.rows_begin, options.window, n_feature_dims});
  for (int64_t i = options.rows_begin; i < end; ++i) {
    const int64_t position = index * options.batch_size + i;
    std::mt19937_64 rng(mix(mix(options.seed, 0x57494eull), static_cast<uint64_t>(position)));
    auto sample = make_pair_sample(data.clip(order_item(items, options.seed, position)), rng,
                                   options.augment);                 // [2, L-1, 262]
    const int64_t person = std::uniform_int_distribution<int64_t>(0, 1)(rng);
    const int64_t last_start = sample.features.size(1) - options.window;
    const int64_t start = std::uniform_int_distribution<int64_t>(0, last_start)(rng);
    auto window = sample.features[person].slice(0, start, start + options.window);  // [W, 262]
    batch.windows[i - options.rows_begin].copy_(normalizer.normalize(to_space(window, options.space)));
  }
  return batch;
}

template <typename Batch>
Prefetcher<Batch>::Prefetcher(std::function<Batch(int64_t)> make, int64_t first, size_t depth)
    : make_(std::move(make)), next_index_(first), depth_(std::max<size_t>(depth, 1)) {
  worker_ = std::thread([this] { run(); });
}

template <typename Batch>
Prefetcher<Batch>::~Prefetcher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

template <typename Batch>
void Prefetcher<Batch>::run() {
  for (;;) {
    int64_t index;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stop_ || (ready_.size() < depth_ && !error_); });
      if (stop_) return;
      index = next_index_++;
    }
    try {
      Batch batch = make_(index);
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(std::move(batch));
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
    }
    changed_.notify_all();
  }
}

template <typename Batch>
Batch Prefetcher<Batch>::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !ready_.empty() || error_; });
  if (ready_.empty()) std::rethrow_exception(error_);
  Batch batch = std::move(ready_.front());
  ready_.pop_front();
  changed_.notify_all();
  return batch;
}

template class Prefetcher<PairBatch>;
template class Prefetcher<WindowBatch>;

}  // namespace hitmm
