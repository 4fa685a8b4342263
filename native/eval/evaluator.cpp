#include "hitmm/eval/evaluator.h"

#include <torch/torch.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "hitmm/core/json_fields.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/features.h"
#include "hitmm/core/module_file.h"
#include "hitmm/core/tensor_checks.h"
#include "hitmm/text/token_batch.h"

namespace hitmm {


void EvaluatorConfig::validate() const {
  const std::string what = "evaluator config";
  if (name.empty()) throw InvalidArgument(what + ": name must not be empty");
  check_int(what, width, 1, 4096, "width");
  check_int(what, word_dims, 1, 4096, "word_dims");
  check_int(what, embed_dims, 1, 4096, "embed_dims");
  check_int(what, max_tokens, 2, kMaxTokensLimit, "max_tokens");
  check_real(what, temperature, 1e-4, 10.0, "temperature");
}

std::string EvaluatorConfig::to_json() const {
  Json j{{"name", name},           {"width", width},           {"word_dims", word_dims},
                       {"embed_dims", embed_dims}, {"max_tokens", max_tokens}, {"temperature", temperature}};
  return j.dump(2);
}

EvaluatorConfig EvaluatorConfig::from_json(const std::string& text, const std::string& source_name) {
  return read_config<EvaluatorConfig>(text, source_name, "evaluator config", [](FieldReader& r, EvaluatorConfig& c) {
    r.text("name", c.name);
    r.integer("width", c.width);
    r.integer("word_dims", c.word_dims);
    r.integer("embed_dims", c.embed_dims);
    r.integer("max_tokens", c.max_tokens);
    r.real("temperature", c.temperature);
  });
}

at::Tensor evaluator_features(const at::Tensor& joints, const at::Tensor& rotations) {
  expect_shape(joints, {2, -1, 22, 3}, "joints");
  expect_shape(rotations, {2, joints.size(1), 22, 4}, "rotations");
  if (joints.size(1) < 2) throw InvalidArgument("joints: the evaluator needs at least 2 frames");
  const auto pair = encode_pair(joints.to(torch::kFloat), rotations.to(torch::kFloat));
  const auto drop = [](const at::Tensor& f) { return f.slice(1, 0, feature_block::contacts); };
  return torch::cat({drop(pair.person1), drop(pair.person2)}, 1);  // [T-1, 516]
}

namespace {

torch::nn::Conv1dOptions halving_conv(int64_t in, int64_t out) {
  return torch::nn::Conv1dOptions(in, out, 4).stride(2).padding(1);
}

// The GRU output at step lengths[b] - 1 of each row: out [B, L, W] -> [B, W].
torch::Tensor last_valid(const torch::Tensor& out, const torch::Tensor& lengths) {
  auto index = (lengths - 1).clamp_min(0).view({-1, 1, 1}).expand({out.size(0), 1, out.size(2)});
  return out.gather(1, index).squeeze(1);
}

torch::Tensor embed(const torch::Tensor& x) {
  return torch::nn::functional::normalize(x, torch::nn::functional::NormalizeFuncOptions().dim(1)) *
         evaluator_embedding_scale;
}

}  // namespace

EvaluatorImpl::EvaluatorImpl(const EvaluatorConfig& config, Vocabulary vocabulary, Normalizer normalizer)
    : config_(config), vocabulary_(std::move(vocabulary)), normalizer_(std::move(normalizer)) {
  config_.validate();
  if (normalizer_.empty() || normalizer_.dims() != evaluator_motion_dims) {
    throw InvalidArgument("evaluator: the normaliser must have " + std::to_string(evaluator_motion_dims) +
                          " dimensions");
  }
  const int64_t w = config_.width;
  conv1 = register_module("conv1", torch::nn::Conv1d(halving_conv(evaluator_motion_dims, w)));
  conv2 = register_module("conv2", torch::nn::Conv1d(halving_conv(w, w)));
  motion_gru = register_module("motion_gru", torch::nn::GRU(torch::nn::GRUOptions(w, w).batch_first(true)));
  motion_out = register_module("motion_out", torch::nn::Linear(w, config_.embed_dims));
  words = register_module("words", torch::nn::Embedding(torch::nn::EmbeddingOptions(vocabulary_.size(),
                                                                                   config_.word_dims)
                                                            .padding_idx(kPadId)));
  text_gru = register_module("text_gru",
                             torch::nn::GRU(torch::nn::GRUOptions(config_.word_dims, w).batch_first(true)));
  text_out = register_module("text_out", torch::nn::Linear(w, config_.embed_dims));
}

torch::Tensor EvaluatorImpl::encode_motion(const torch::Tensor& features, const torch::Tensor& lengths) {
  expect_shape(features, {-1, -1, evaluator_motion_dims}, "features");
  expect_shape(lengths, {features.size(0)}, "lengths");
  auto h = torch::leaky_relu(conv1->forward(features.transpose(1, 2)), 0.2);  // [B, W, ceil(T/2)]
  h = torch::leaky_relu(conv2->forward(h), 0.2).transpose(1, 2);             // [B, ceil(T/4), W]
  auto steps = torch::div(torch::div(lengths + 1, 2, "floor") + 1, 2, "floor");  // ceil(ceil(l/2)/2)
  steps = steps.clamp(1, h.size(1));
  auto out = std::get<0>(motion_gru->forward(h));                            // [B, T/4, W]
  auto valid = (torch::arange(out.size(1)).unsqueeze(0) < steps.unsqueeze(1)).unsqueeze(2).to(out.dtype());
  auto pooled = (out * valid).sum(1) / steps.unsqueeze(1).to(out.dtype());   // [B, W] mean over valid steps
  return embed(motion_out->forward(pooled));                                 // [B, E]
}

torch::Tensor EvaluatorImpl::encode_text(const std::vector<std::string>& captions) {
  const auto batch = make_token_batch(vocabulary_, captions, config_.max_tokens);
  auto lengths = (~batch.padding_mask).sum(1);                               // [B]
  auto out = std::get<0>(text_gru->forward(words->forward(batch.ids)));      // [B, L, W]
  return embed(text_out->forward(last_valid(out, lengths)));                 // [B, E]
}

std::pair<torch::Tensor, torch::Tensor> EvaluatorImpl::pad_batch(const std::vector<at::Tensor>& features) const {
  if (features.empty()) throw InvalidArgument("features: the batch is empty");
  int64_t longest = 0;
  for (size_t i = 0; i < features.size(); ++i) {
    expect_shape(features[i], {-1, evaluator_motion_dims}, "features[" + std::to_string(i) + "]");
    if (features[i].size(0) < 1) throw InvalidArgument("features[" + std::to_string(i) + "] has no frames");
    longest = std::max(longest, features[i].size(0));
  }
  // At least 4 zero frames after every clip, so the convolutions read the same zeros whatever the
  // batch's longest clip is (see the header).
  const int64_t frames = (longest + 3) / 4 * 4 + 4;
  auto padded = torch::zeros({static_cast<int64_t>(features.size()), frames, evaluator_motion_dims});
  auto lengths = torch::empty({static_cast<int64_t>(features.size())}, torch::kLong);
  for (size_t i = 0; i < features.size(); ++i) {
    const int64_t n = features[i].size(0);
    padded[i].slice(0, 0, n).copy_(normalizer_.normalize(features[i].to(torch::kFloat)));
    lengths[i] = n;
  }
  return {padded, lengths};
}

torch::Tensor EvaluatorImpl::embed_motions(const std::vector<at::Tensor>& features, int64_t batch_size) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> parts;
  for (size_t start = 0; start < features.size(); start += batch_size) {
    const size_t end = std::min(features.size(), start + static_cast<size_t>(batch_size));
    auto [x, lengths] = pad_batch({features.begin() + start, features.begin() + end});
    parts.push_back(encode_motion(x, lengths));
  }
  if (parts.empty()) throw InvalidArgument("features: nothing to embed");
  return torch::cat(parts, 0);
}

torch::Tensor EvaluatorImpl::embed_texts(const std::vector<std::string>& captions, int64_t batch_size) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> parts;
  for (size_t start = 0; start < captions.size(); start += batch_size) {
    const size_t end = std::min(captions.size(), start + static_cast<size_t>(batch_size));
    parts.push_back(encode_text({captions.begin() + start, captions.begin() + end}));
  }
  if (parts.empty()) throw InvalidArgument("captions: nothing to embed");
  return torch::cat(parts, 0);
}

torch::Tensor EvaluatorImpl::contrastive_loss(const torch::Tensor& text, const torch::Tensor& motion,
                                              const torch::Tensor& exclude) const {
  expect_shape(motion, {text.size(0), text.size(1)}, "motion");
  const double scale = evaluator_embedding_scale * evaluator_embedding_scale * config_.temperature;
  auto logits = torch::matmul(text, motion.t()) / scale;  // cosine / temperature [B, B]
  if (exclude.defined()) {
    expect_shape(exclude, {text.size(0), text.size(0)}, "exclude");
    logits = logits.masked_fill(exclude, -1e9);
  }
  auto target = torch::arange(text.size(0), torch::kLong);
  return 0.5 * (torch::cross_entropy_loss(logits, target) + torch::cross_entropy_loss(logits.t(), target));
}

void save_evaluator(const std::string& path, Evaluator& evaluator, const std::string& metadata_json) {
  if (!evaluator) throw InvalidArgument("saving the evaluator: it is empty");
  write_module_file(path, evaluator_file_kind, evaluator_file_version,
                    {{"config", evaluator->config().to_json()},
                     {"vocabulary", evaluator->vocabulary().to_json()},
                     {"normalizer", evaluator->normalizer().to_json()},
                     {"metadata", metadata_json}},
                    *evaluator);
}

Evaluator load_evaluator(const std::string& path) {
  const auto file = ModuleFile::read(path, evaluator_file_kind, evaluator_file_version);
  Evaluator evaluator(EvaluatorConfig::from_json(file.text("config"), path),
                      Vocabulary::from_json(file.text("vocabulary"), path),
                      Normalizer::from_json(file.text("normalizer"), path));
  file.load_weights(*evaluator);
  evaluator->eval();
  return evaluator;
}

}  // namespace hitmm
