#include "hitmm/text/text_config.h"

#include <cmath>

#include "hitmm/core/json_fields.h"
#include "hitmm/text/vocabulary.h"

namespace hitmm {

namespace {

const char* const what = "text encoder config";

}  // namespace

void TextEncoderConfig::validate() const {
  check_int(what, vocab_size, kNumSpecialTokens + 1, int64_t{1} << 24, "vocab_size");
  check_int(what, width, 1, 4096, "width");
  check_int(what, n_layers, 1, 48, "n_layers");
  check_int(what, n_heads, 1, 64, "n_heads");
  if (width % n_heads != 0) {
    throw InvalidArgument(std::string(what) + ": width = " + std::to_string(width) +
                          " must be a multiple of n_heads = " + std::to_string(n_heads));
  }
  check_int(what, ffn_width, 1, 65536, "ffn_width");
  check_int(what, max_tokens, 2, kMaxTokensLimit, "max_tokens");
  if (!std::isfinite(dropout) || dropout < 0.0 || dropout >= 1.0) {
    throw InvalidArgument(std::string(what) + ": dropout = " + std::to_string(dropout) +
                          " is outside the allowed range [0, 1)");
  }
  if (pooling != "mean" && pooling != "cls") {
    throw InvalidArgument(std::string(what) + ": pooling = \"" + pooling +
                          "\" is not allowed: use \"mean\" or \"cls\"");
  }
}

std::string TextEncoderConfig::to_json() const {
  Json j = {{"vocab_size", vocab_size}, {"width", width},         {"n_layers", n_layers},
            {"n_heads", n_heads},       {"ffn_width", ffn_width}, {"max_tokens", max_tokens},
            {"dropout", dropout},       {"pooling", pooling}};
  return j.dump(1);
}

TextEncoderConfig TextEncoderConfig::from_json(const std::string& text,
                                               const std::string& source_name) {
  return read_config<TextEncoderConfig>(text, source_name, what, [](FieldReader& r, TextEncoderConfig& c) {
    r.integer("vocab_size", c.vocab_size);
    r.integer("width", c.width);
    r.integer("n_layers", c.n_layers);
    r.integer("n_heads", c.n_heads);
    r.integer("ffn_width", c.ffn_width);
    r.integer("max_tokens", c.max_tokens);
    r.real("dropout", c.dropout);
    r.text("pooling", c.pooling);
  });
}

bool operator==(const TextEncoderConfig& a, const TextEncoderConfig& b) {
  return a.vocab_size == b.vocab_size && a.width == b.width && a.n_layers == b.n_layers &&
         a.n_heads == b.n_heads && a.ffn_width == b.ffn_width && a.max_tokens == b.max_tokens &&
         a.dropout == b.dropout && a.pooling == b.pooling;
}

}  // namespace hitmm
