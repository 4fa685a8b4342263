// The text layer of hitmm: a caption becomes the condition vector of the generator.
//
//   text -> LexicalFrontEnd (lexical_front_end.h: words the vocabulary lacks -> its words, by WordNet)
//        -> split_words (caption_tokenizer.h) -> Vocabulary ids (vocabulary.h)
//        -> TokenBatch ids [B, L] (token_batch.h) -> TextEncoder -> cond [B, Dt]
//        -> TMT [B, 2n] -> TRT [B, 2n, Q] -> RVQ decoder -> joints -> keyframes
//
// Two encoders implement this interface:
//   BuiltinTextEncoder     (builtin_text_encoder.h): a small transformer trained with the
//                          generator, with its own vocabulary;
//   TorchScriptTextEncoder (torchscript_text_encoder.h): a frozen scripted module a user brings,
//                          e.g. an exported CLIP ViT-L/14 text tower, int64 ids [B, L] -> [B, D].
//
// Example:
//   std::unique_ptr<hitmm::TextEncoder> text = ...;
//   auto batch = text->tokenize({"one person waves, the other waves back"});
//   if (batch.n_unknown[0] == batch.n_words[0]) warn("only unknown words");
//   auto cond = text->encode_tokens(batch);   // [1, text->dim()]
#pragma once
#include <torch/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/text/token_batch.h"
#include "hitmm/text/vocabulary.h"

namespace hitmm {

class TextEncoder {
 public:
  virtual ~TextEncoder() = default;

  virtual std::string kind() const = 0;  // "builtin" or "torchscript"
  virtual int64_t dim() const = 0;       // Dt, the size of the sentence vector
  virtual const Vocabulary& vocabulary() const = 0;
  virtual int64_t max_tokens() const = 0;      // ids per caption, [CLS] included
  virtual bool pad_to_max_tokens() const = 0;  // whether L is always max_tokens

  // Captions -> ids [B, L] with per-caption word / unknown / truncated counts. InvalidArgument
  // naming texts[i] for a caption the tokenizer refuses (empty, too long, invalid UTF-8).
  TokenBatch tokenize(const std::vector<std::string>& texts) const;

  // ids of tokenize() -> sentence vectors [B, Dt] float32.
  virtual torch::Tensor encode_tokens(const TokenBatch& batch) = 0;

  // tokenize + encode_tokens: texts [B] -> [B, Dt] float32.
  torch::Tensor encode(const std::vector<std::string>& texts);
};

}  // namespace hitmm
