#include "hitmm/core/utf8.h"

namespace hitmm {

char32_t decode_utf8(const std::string& text, std::size_t& i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  unsigned char lead = byte(i);
  if (lead < 0x80) {
    ++i;
    return lead;
  }
  int n_continuation = 0;
  char32_t cp = 0;
  char32_t min_cp = 0;
  if ((lead & 0xE0) == 0xC0) {
    n_continuation = 1;
    cp = lead & 0x1F;
    min_cp = 0x80;
  } else if ((lead & 0xF0) == 0xE0) {
    n_continuation = 2;
    cp = lead & 0x0F;
    min_cp = 0x800;
  } else if ((lead & 0xF8) == 0xF0) {
    n_continuation = 3;
    cp = lead & 0x07;
    min_cp = 0x10000;
  } else {
    return invalid_code_point;
  }
  if (i + static_cast<std::size_t>(n_continuation) >= text.size()) return invalid_code_point;
  for (int k = 1; k <= n_continuation; ++k) {
    unsigned char c = byte(i + k);
    if ((c & 0xC0) != 0x80) return invalid_code_point;
    cp = (cp << 6) | (c & 0x3F);
  }
  if (cp < min_cp || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return invalid_code_point;
  i += n_continuation + 1;
  return cp;
}

bool is_valid_utf8(const std::string& text) { return first_invalid_utf8(text) == std::string::npos; }

std::size_t first_invalid_utf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t start = i;
    if (decode_utf8(text, i) == invalid_code_point) return start;
  }
  return std::string::npos;
}

}  // namespace hitmm
