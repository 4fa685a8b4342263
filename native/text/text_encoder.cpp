#include "hitmm/text/text_encoder.h"

namespace hitmm {

TokenBatch TextEncoder::tokenize(const std::vector<std::string>& texts) const {
  return make_token_batch(vocabulary(), texts, max_tokens(), pad_to_max_tokens());
}

torch::Tensor TextEncoder::encode(const std::vector<std::string>& texts) {
  return encode_tokens(tokenize(texts));
}

}  // namespace hitmm
