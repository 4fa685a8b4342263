#include "hitmm/text/text_config.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hitmm/motion/errors.h"
#include "hitmm/text/vocabulary.h"

namespace hitmm {

namespace {

using Json = nlohmann::json;

void check_int(int64_t value, int64_t lo, int64_t hi, const std::string& field) {
  if (value < lo || value > hi) {
    throw InvalidArgument("text encoder config: " + field + " = " + std::to_string(value) +
                          " is outside the allowed range [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
  }
}

}  // namespace

void TextEncoderConfig::validate() const {
  check_int(vocab_size, kNumSpecialTokens + 1, int64_t{1} << 24, "vocab_size");
  check_int(width, 1, 4096, "width");
  check_int(n_layers, 1, 48, "n_layers");
  check_int(n_heads, 1, 64, "n_heads");
  if (width % n_heads != 0) {
    throw InvalidArgument("text encoder config: width = " + std::to_string(width) +
                          " must be a multiple of n_heads = " + std::to_string(n_heads));
  }
  check_int(ffn_width, 1, 65536, "ffn_width");
  check_int(max_tokens, 2, kMaxTokensLimit, "max_tokens");
  if (!std::isfinite(dropout) || dropout < 0.0 || dropout >= 1.0) {
    throw InvalidArgument("text encoder config: dropout = " + std::to_string(dropout) +
                          " is outside the allowed range [0, 1)");
  }
  if (pooling != "mean" && pooling != "cls") {
    throw InvalidArgument("text encoder config: pooling = \"" + pooling +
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
  auto fail = [&](const std::string& what) -> FormatError {
    return FormatError(source_name + ": text encoder config " + what);
  };
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw fail(std::string("is not valid JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw fail("must be a JSON object");
  TextEncoderConfig c;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    const Json& v = it.value();
    auto integer = [&](int64_t& out) {
      if (!v.is_number_integer()) throw fail("field " + key + " must be an integer");
      out = v.get<int64_t>();
    };
    if (key == "vocab_size") {
      integer(c.vocab_size);
    } else if (key == "width") {
      integer(c.width);
    } else if (key == "n_layers") {
      integer(c.n_layers);
    } else if (key == "n_heads") {
      integer(c.n_heads);
    } else if (key == "ffn_width") {
      integer(c.ffn_width);
    } else if (key == "max_tokens") {
      integer(c.max_tokens);
    } else if (key == "dropout") {
      if (!v.is_number()) throw fail("field dropout must be a number");
      c.dropout = v.get<double>();
    } else if (key == "pooling") {
      if (!v.is_string()) throw fail("field pooling must be a string");
      c.pooling = v.get<std::string>();
    } else {
      throw fail("field " + key + " is not a text encoder config field");
    }
  }
  try {
    c.validate();
  } catch (const InvalidArgument& e) {
    throw FormatError(source_name + ": " + e.what());
  }
  return c;
}

bool operator==(const TextEncoderConfig& a, const TextEncoderConfig& b) {
  return a.vocab_size == b.vocab_size && a.width == b.width && a.n_layers == b.n_layers &&
         a.n_heads == b.n_heads && a.ffn_width == b.ffn_width && a.max_tokens == b.max_tokens &&
         a.dropout == b.dropout && a.pooling == b.pooling;
}

}  // namespace hitmm
