#include "hitmm/text/token_batch.h"

#include <algorithm>

#include "hitmm/core/errors.h"

namespace hitmm {

TokenBatch make_token_batch(const Vocabulary& vocabulary, const std::vector<std::string>& texts,
                            int64_t max_tokens, bool pad_to_max_tokens) {
  if (texts.empty()) {
    throw InvalidArgument("texts: the batch is empty; give at least one caption");
  }
  std::vector<EncodedCaption> encoded;
  encoded.reserve(texts.size());
  for (std::size_t b = 0; b < texts.size(); ++b) {
    try {
      encoded.push_back(vocabulary.encode(texts[b], max_tokens));
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("texts[" + std::to_string(b) + "]: " + e.what());
    }
  }
  int64_t L = pad_to_max_tokens ? max_tokens : 0;
  for (const auto& e : encoded) L = std::max<int64_t>(L, static_cast<int64_t>(e.ids.size()));
  const auto B = static_cast<int64_t>(texts.size());
  TokenBatch batch;
  batch.ids = torch::full({B, L}, kPadId, torch::kInt64);  // [B, L]
  auto ids = batch.ids.accessor<int64_t, 2>();
  for (int64_t b = 0; b < B; ++b) {
    const auto& e = encoded[static_cast<std::size_t>(b)];
    for (std::size_t t = 0; t < e.ids.size(); ++t) ids[b][static_cast<int64_t>(t)] = e.ids[t];
    batch.n_words.push_back(e.n_words);
    batch.n_unknown.push_back(e.n_unknown);
    batch.n_truncated.push_back(e.n_truncated);
  }
  batch.padding_mask = batch.ids.eq(kPadId);  // [B, L]
  return batch;
}

}  // namespace hitmm
