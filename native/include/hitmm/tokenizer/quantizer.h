// One vector-quantizer layer with an EMA codebook and dead-code reset.
//
// Rows x [N, code_dim] -> the nearest code of each row (squared Euclidean distance).
// In training (is_training()), forward() also:
//   - on its first call, fills the codebook with random rows of x (with replacement when
//     N < n_codes) and sets code_sum = codebook, code_count = 1;
//   - chooses codes by argmin distance, or Gumbel-sampled from softmax(-distance / temperature)
//     when QuantizerConfig::gumbel_sampling is on;
//   - updates code_count <- decay * code_count + (1 - decay) * assignments and
//     code_sum <- decay * code_sum + (1 - decay) * (sum of the rows assigned);
//   - resets every code whose code_count < dead_code_threshold to a random row of x
//     (code_sum = that row, code_count = 1); then codebook = code_sum / code_count.
// The returned codes are those chosen before the update. Outside training it only looks up.
// codebook, code_sum, code_count and initialized are registered buffers, changed only in place,
// so a saved module resumes training exactly. All randomness comes from the generator passed in.
//
// Data-parallel training (train/distributed.h) gives each quantizer the ranks' collectives: the
// EMA statistics (assigned row sums and counts) are then summed over the ranks, and the rows that
// initialise the codebook or replace dead codes are drawn from every rank's rows, so all ranks
// keep one codebook, the one a single process training on the whole batch would have up to how
// ties between identical codes fall (matrix products over other batch shapes can round them apart).
#pragma once
#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/nn/pimpl.h>

#include <cstdint>
#include <memory>

#include "hitmm/tokenizer/tokenizer_config.h"

namespace hitmm {

// A CPU generator seeded with `seed`: the one way randomness enters the tokenizer.
at::Generator seeded_generator(uint64_t seed);

struct QuantizerStep {
  torch::Tensor codes;       // [N, code_dim] the chosen codes, no gradient
  torch::Tensor indices;     // [N] int64
  torch::Tensor commitment;  // scalar MSE(x, sg(codes)); gradient flows to x
};

// Collectives over the data-parallel ranks (every rank calls them in the same order).
struct CodebookCollectives {
  virtual ~CodebookCollectives() = default;
  virtual void all_reduce_sum(torch::Tensor& tensor) = 0;                   // in place
  virtual torch::Tensor all_gather_rows(const torch::Tensor& rows) = 0;     // rank order
};

class QuantizerImpl : public torch::nn::Module {
 public:
  explicit QuantizerImpl(const QuantizerConfig& config);

  QuantizerStep forward(const torch::Tensor& x, const at::Generator& generator);  // x [N, code_dim]

  torch::Tensor nearest(const torch::Tensor& x) const;  // [N, code_dim] -> [N] int64
  torch::Tensor lookup(
      const torch::Tensor& indices) const;  // [...] int64, -1 -> zeros: [..., code_dim]

  // Sets the codebook to `codes` [n_codes, code_dim] with code_sum = codes, code_count = 1, and
  // marks it initialised (for tests and for seeding a codebook from elsewhere).
  void set_codebook(const torch::Tensor& codes);
  bool is_initialized() const;
  // nullptr (the default): this process's rows are the whole batch.
  void set_collectives(std::shared_ptr<CodebookCollectives> collectives) { collectives_ = std::move(collectives); }
  int64_t n_codes() const { return config_.n_codes; }
  int64_t code_dim() const { return config_.code_dim; }

  torch::Tensor codebook;     // [n_codes, code_dim] float32
  torch::Tensor code_sum;     // [n_codes, code_dim] float32, EMA of assigned row sums
  torch::Tensor code_count;   // [n_codes] float32, EMA of assignment counts
  torch::Tensor initialized;  // [] float32, 1 once the codebook holds data

 private:
  torch::Tensor distances(const torch::Tensor& x) const;  // [N, D] -> [N, n_codes]
  void init_codebook(const torch::Tensor& x, const at::Generator& generator);
  void update_codebook(const torch::Tensor& x, const torch::Tensor& indices,
                       const at::Generator& generator);

  torch::Tensor all_rows(const torch::Tensor& x) const;  // x, or every rank's x

  QuantizerConfig config_;
  std::shared_ptr<CodebookCollectives> collectives_;
};
TORCH_MODULE(Quantizer);

}  // namespace hitmm
