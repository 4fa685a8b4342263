// A batch of captions as padded id tensors, the input of every text encoder.
//
//   texts [B] --Vocabulary::encode--> ids [B, L] int64 ([CLS] w1 ... [PAD] [PAD]),
//                                     padding_mask [B, L] bool (true at [PAD])
// L is the longest caption of the batch (in ids), or max_tokens when pad_to_max_tokens is set
// (for scripted encoders with a fixed context length, such as CLIP's 77).
#pragma once
#include <torch/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hitmm/text/vocabulary.h"

namespace hitmm {

struct TokenBatch {
  torch::Tensor ids;                 // [B, L] int64, kPadId after each caption
  torch::Tensor padding_mask;        // [B, L] bool, true at kPadId positions
  std::vector<int64_t> n_words;      // [B] words of each caption
  std::vector<int64_t> n_unknown;    // [B] words that became [UNK]
  std::vector<int64_t> n_truncated;  // [B] words dropped at max_tokens

  int64_t batch_size() const { return static_cast<int64_t>(n_words.size()); }
};

// InvalidArgument when texts is empty ("texts: the batch is empty ...") or a caption is refused
// ("texts[i]: text: ..."), see Vocabulary::encode.
TokenBatch make_token_batch(const Vocabulary& vocabulary, const std::vector<std::string>& texts,
                            int64_t max_tokens, bool pad_to_max_tokens = false);

}  // namespace hitmm
