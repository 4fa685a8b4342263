// The evaluator ("InterCLIP"-style): a motion encoder over both persons' features and a text
// encoder, trained contrastively so that a caption and its interaction land close together. The
// metrics of eval/metrics.h are computed on its embeddings.
//
// Its architecture and seed are independent of the generator's text encoder (a transformer): both
// of its encoders are convolution / GRU networks, so the generator is not graded by itself.
//
//   interaction joints [2, T, 22, 3] + rotations [2, T, 22, 4]
//     --evaluator_features--> [T-1, 516]: each person's 262-d features in person 1's frame with
//                             the 4 foot-contact dims dropped (258 + 258)
//     --normalise (the evaluator's own statistics)--> conv k4 s2 (x2) [B, ceil(T'/4), W] --GRU-->
//     the mean of its outputs over the valid steps [B, W] (every moment counts alike, so an edit
//     of the end weighs as much as one of the start) --linear--> [B, E] --L2 normalise, x6--> embedding
//   caption --Vocabulary--> ids [B, L] --embedding--> [B, L, We] --GRU--> last valid state
//     --linear--> [B, E] --L2 normalise, x6--> embedding
// Embeddings are L2-normalised and scaled by 6 (InterGen scales its embeddings by 6 before FID), so
// distances lie in [0, 12]. Padding does not change an embedding: the motion's padding is zeros,
// which is what the convolutions pad with, and both GRUs are read at valid steps only (the text GRU
// at its last one).
#pragma once
#include <torch/nn/module.h>
#include <torch/nn/modules/conv.h>
#include <torch/nn/modules/embedding.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/rnn.h>
#include <torch/nn/pimpl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/motion/normalizer.h"
#include "hitmm/text/vocabulary.h"

namespace hitmm {

constexpr int64_t evaluator_motion_dims = 2 * 258;  // both persons, contacts dropped
constexpr double evaluator_embedding_scale = 6.0;

struct EvaluatorConfig {
  std::string name = "default";
  int64_t width = 192;        // GRU state and convolution channels
  int64_t word_dims = 128;    // word embedding
  int64_t embed_dims = 256;   // joint embedding E
  int64_t max_tokens = 48;    // caption ids kept ([CLS] + words)
  double temperature = 0.07;  // of the contrastive loss

  void validate() const;  // InvalidArgument naming the field and its range
  std::string to_json() const;
  static EvaluatorConfig from_json(const std::string& text, const std::string& source_name);
};

// Joints [2, T, 22, 3] and local rotations [2, T, 22, 4] (T >= 2) -> features [T-1, 516].
at::Tensor evaluator_features(const at::Tensor& joints, const at::Tensor& rotations);

class EvaluatorImpl : public torch::nn::Module {
 public:
  EvaluatorImpl(const EvaluatorConfig& config, Vocabulary vocabulary, Normalizer normalizer);

  // Normalised, padded features [B, T, 516] and lengths [B] (1..T) -> embeddings [B, E].
  torch::Tensor encode_motion(const torch::Tensor& features, const torch::Tensor& lengths);
  // Captions -> embeddings [B, E] (InvalidArgument naming the caption that is refused).
  torch::Tensor encode_text(const std::vector<std::string>& captions);
  // Unnormalised features of clips, each [T_i - 1, 516] -> embeddings [N, E], in batches, no grad.
  torch::Tensor embed_motions(const std::vector<at::Tensor>& features, int64_t batch_size = 64);
  torch::Tensor embed_texts(const std::vector<std::string>& captions, int64_t batch_size = 256);
  // Symmetric InfoNCE of matching pairs (row i of each); exclude [B, B] bool (symmetric, false on
  // the diagonal) marks pairs that are not counted as negatives.
  torch::Tensor contrastive_loss(const torch::Tensor& text, const torch::Tensor& motion,
                                 const torch::Tensor& exclude = {}) const;

  // Unnormalised features list -> padded normalised [B, T, 516] and lengths [B].
  std::pair<torch::Tensor, torch::Tensor> pad_batch(const std::vector<at::Tensor>& features) const;

  const EvaluatorConfig& config() const { return config_; }
  const Vocabulary& vocabulary() const { return vocabulary_; }
  const Normalizer& normalizer() const { return normalizer_; }

  torch::nn::Conv1d conv1{nullptr}, conv2{nullptr};
  torch::nn::GRU motion_gru{nullptr};
  torch::nn::Linear motion_out{nullptr};
  torch::nn::Embedding words{nullptr};
  torch::nn::GRU text_gru{nullptr};
  torch::nn::Linear text_out{nullptr};

 private:
  EvaluatorConfig config_;
  Vocabulary vocabulary_;
  Normalizer normalizer_;
};
TORCH_MODULE(Evaluator);

constexpr const char* evaluator_file_kind = "hitmm.evaluator";
constexpr int evaluator_file_version = 1;

// Atomic write of config, vocabulary, normaliser, metadata and weights (module_file.h).
void save_evaluator(const std::string& path, Evaluator& evaluator, const std::string& metadata_json = "{}");
// FormatError / IoError naming the file; the evaluator is returned in eval mode.
Evaluator load_evaluator(const std::string& path);

}  // namespace hitmm
