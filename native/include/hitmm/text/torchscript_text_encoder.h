// A frozen text encoder loaded from a TorchScript file (torch::jit::load), e.g. the text tower of
// CLIP ViT-L/14 that the paper uses, exported by the user with torch.jit.script / trace.
//
//   texts [B] -> make_token_batch(vocabulary, texts, max_tokens, pad_to_max_tokens)
//     -> ids [B, L] int64 -> module.forward(ids) -> [B, D] (converted to float32)
//
// The module's forward must take ONE int64 tensor [B, L] and return ONE floating tensor [B, D].
// Its ids are those of a hitmm Vocabulary ([PAD] = 0, [UNK] = 1, [CLS] = 2, then words): either
// the vocabulary JSON file next to the module (default: the module path with its extension
// replaced by ".vocab.json", "clip.pt" -> "clip.vocab.json") or a Vocabulary given in code.
// hitmm has no BPE tokenizer: a CLIP export must map these word ids to its own tokens inside
// its forward (or be exported with a matching word-level vocabulary).
// Loading runs forward once on a probe batch [2, L] to learn D and check the output shape.
// The module runs in eval mode without gradients (it is never trained here).
#pragma once
#include <torch/script.h>

#include <cstdint>
#include <memory>
#include <string>

#include "hitmm/text/text_encoder.h"
#include "hitmm/text/vocabulary.h"

namespace hitmm {

struct TorchScriptEncoderOptions {
  std::string module_path;        // the TorchScript archive (.pt)
  std::string vocabulary_path;    // empty: default_vocabulary_path(module_path)
  int64_t max_tokens = 77;        // ids per caption, [CLS] included (CLIP's context length)
  bool pad_to_max_tokens = true;  // always pass L = max_tokens (fixed-length models)

  void validate() const;  // InvalidArgument naming the field and its allowed range
};

// "dir/clip.pt" -> "dir/clip.vocab.json" (an extension-less path gets ".vocab.json" appended).
std::string default_vocabulary_path(const std::string& module_path);

class TorchScriptTextEncoder : public TextEncoder {
 public:
  // IoError naming the file when the module or vocabulary cannot be read; FormatError naming it
  // when the module is not a TorchScript archive, has no forward, or its forward does not map
  // ids [B, L] to a floating [B, D]; FormatError naming the vocabulary file when it is malformed.
  static std::unique_ptr<TorchScriptTextEncoder> load(const TorchScriptEncoderOptions& options);
  // The same with a vocabulary given in code (options.vocabulary_path is ignored).
  static std::unique_ptr<TorchScriptTextEncoder> load(const TorchScriptEncoderOptions& options,
                                                      Vocabulary vocabulary);

  std::string kind() const override { return "torchscript"; }
  int64_t dim() const override { return dim_; }
  const Vocabulary& vocabulary() const override { return vocabulary_; }
  int64_t max_tokens() const override { return options_.max_tokens; }
  bool pad_to_max_tokens() const override { return options_.pad_to_max_tokens; }
  const std::string& module_path() const { return options_.module_path; }

  // FormatError naming the module file if its forward fails or returns a shape other than
  // [B, dim()].
  torch::Tensor encode_tokens(const TokenBatch& batch) override;  // [B, D] float32

 private:
  TorchScriptTextEncoder(torch::jit::Module module, Vocabulary vocabulary,
                         TorchScriptEncoderOptions options);
  torch::Tensor run(const torch::Tensor& ids, int64_t expected_dim);  // [B, L] -> [B, D]

  torch::jit::Module module_;
  Vocabulary vocabulary_;
  TorchScriptEncoderOptions options_;
  int64_t dim_ = 0;
};

}  // namespace hitmm
