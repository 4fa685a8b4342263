#include "hitmm/text/caption_tokenizer.h"

#include <cstdint>

#include "hitmm/core/errors.h"
#include "hitmm/core/utf8.h"

namespace hitmm {

namespace {

void append_utf8(char32_t cp, std::string& out) {
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

bool is_separator_space(char32_t cp) {
  if (cp < 0x20 || cp == 0x20 || cp == 0x7F || (cp >= 0x80 && cp <= 0xA0)) return true;
  if (cp == 0x1680 || (cp >= 0x2000 && cp <= 0x200D) || cp == 0x2028 || cp == 0x2029 ||
      cp == 0x202F || cp == 0x205F || cp == 0x3000 || cp == 0xFEFF) {
    return true;
  }
  return false;
}

// Single punctuation code points outside ASCII: Latin-1 ¡ § « soft-hyphen ¶ · » ¿, CJK 、。〃,
// full-width ！，．：；？.
constexpr char32_t kPunctuationMarks[] = {0xA1,   0xA7,   0xAB,   0xAD,   0xB6,   0xB7,
                                          0xBB,   0xBF,   0x3001, 0x3002, 0x3003, 0xFF01,
                                          0xFF0C, 0xFF0E, 0xFF1A, 0xFF1B, 0xFF1F};

bool is_punctuation(char32_t cp) {
  if ((cp >= 0x21 && cp <= 0x2F) || (cp >= 0x3A && cp <= 0x40) || (cp >= 0x5B && cp <= 0x60) ||
      (cp >= 0x7B && cp <= 0x7E)) {
    return true;
  }
  for (char32_t mark : kPunctuationMarks) {
    if (cp == mark) return true;
  }
  return (cp >= 0x2010 && cp <= 0x205E) || (cp >= 0x300C && cp <= 0x300F);
}

char32_t to_lower(char32_t cp) {
  if (cp >= 'A' && cp <= 'Z') return cp + 0x20;
  if (cp < 0xC0) return cp;
  if (cp <= 0xDE) return cp == 0xD7 ? cp : cp + 0x20;  // Latin-1 capitals, not the sign x
  if (cp >= 0x100 && cp <= 0x17F) {                    // Latin Extended-A
    if (cp == 0x130) return 'i';
    if (cp == 0x178) return 0xFF;
    bool even_upper = (cp <= 0x137) || (cp >= 0x14A && cp <= 0x177);
    bool odd_upper = (cp >= 0x139 && cp <= 0x148) || (cp >= 0x179 && cp <= 0x17E);
    if (even_upper && cp % 2 == 0) return cp + 1;
    if (odd_upper && cp % 2 == 1) return cp + 1;
    return cp;
  }
  if (cp == 0x386) return 0x3AC;  // Greek capitals with tonos
  if (cp >= 0x388 && cp <= 0x38A) return cp + 0x25;
  if (cp == 0x38C) return 0x3CC;
  if (cp == 0x38E || cp == 0x38F) return cp + 0x3F;
  if (cp >= 0x391 && cp <= 0x3A9 && cp != 0x3A2) return cp + 0x20;
  if (cp >= 0x400 && cp <= 0x40F) return cp + 0x50;  // Cyrillic
  if (cp >= 0x410 && cp <= 0x42F) return cp + 0x20;
  return cp;
}

[[noreturn]] void fail_utf8(std::size_t byte_offset) {
  throw InvalidArgument("text: invalid UTF-8 at byte " + std::to_string(byte_offset) +
                        "; UTF-8 is required");
}

}  // namespace

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::string current;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t start = i;
    char32_t cp = decode_utf8(text, i);
    if (cp == invalid_code_point) fail_utf8(start);
    if (is_separator_space(cp) || is_punctuation(cp)) {
      if (!current.empty()) words.push_back(std::move(current));
      current.clear();
    } else {
      append_utf8(to_lower(cp), current);
    }
  }
  if (!current.empty()) words.push_back(std::move(current));
  return words;
}

std::vector<std::string> tokenize_caption(const std::string& text) {
  const std::string allowed = "a caption must hold 1 to " + std::to_string(kMaxCaptionBytes) +
                              " bytes of UTF-8 and 1 to " + std::to_string(kMaxCaptionWords) +
                              " words";
  if (text.empty()) throw InvalidArgument("text: is empty; " + allowed);
  if (text.size() > kMaxCaptionBytes) {
    throw InvalidArgument("text: " + std::to_string(text.size()) +
                          " bytes is outside the allowed range [1, " +
                          std::to_string(kMaxCaptionBytes) + "] bytes");
  }
  auto words = split_words(text);
  if (words.empty()) {
    throw InvalidArgument("text: has no words (only spaces or punctuation); " + allowed);
  }
  if (words.size() > kMaxCaptionWords) {
    throw InvalidArgument("text: " + std::to_string(words.size()) +
                          " words is outside the allowed range [1, " +
                          std::to_string(kMaxCaptionWords) + "] words");
  }
  return words;
}

void check_caption(const std::string& text) { tokenize_caption(text); }

}  // namespace hitmm
