// Caption tokenizer: one UTF-8 sentence -> lower-case words.
//
//   "One person WAVES; the other waves back!" -> ["one", "person", "waves", "the", "other",
//                                                 "waves", "back"]
//
// Rules, applied code point by code point:
//   - The text must be valid UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF);
//     otherwise InvalidArgument naming the field "text".
//   - Whitespace (ASCII and Unicode spaces, line/paragraph separators) and control characters
//     separate words.
//   - Punctuation is DROPPED and also separates words: ASCII punctuation and symbols
//     (!"#$%&'()*+,-./:;<=>?@[\]^_`{|}~), the Latin-1 marks ¡ § « ¶ · » ¿ and soft hyphen,
//     U+2010..U+205E (dashes, quotes, ellipsis, ...), CJK 、。〃「」『』 and the full-width
//     ！，．：；？. So "person's" -> ["person", "s"] and "high-five" -> ["high", "five"].
//   - Every other code point is part of a word, so digits and letters of any script are kept
//     ("café", "привет", "日本").
//   - Lower-casing: ASCII, Latin-1 Supplement, Latin Extended-A, Greek and Cyrillic capitals are
//     mapped to their small letters; other scripts are kept as they are (no Unicode tables).
//
// A caption passed to a model must hold 1..kMaxCaptionBytes bytes and 1..kMaxCaptionWords words
// (check_caption / tokenize_caption); split_words applies the same rules without the limits,
// for counting words of training captions of any length.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "hitmm/core/utf8.h"  // is_valid_utf8

namespace hitmm {

constexpr std::size_t kMaxCaptionBytes = 512;  // bytes of UTF-8 in one caption
constexpr std::size_t kMaxCaptionWords = 64;   // words of one caption after tokenisation

// The words of `text` by the rules above; InvalidArgument ("text: ... UTF-8 is required") on
// invalid UTF-8. No length limits; may return no words.
std::vector<std::string> split_words(const std::string& text);

// The words of a caption for a model: split_words plus the limits. InvalidArgument naming "text"
// and the allowed range when the text is empty, longer than kMaxCaptionBytes bytes, has no word
// (only spaces or punctuation) or has more than kMaxCaptionWords words.
std::vector<std::string> tokenize_caption(const std::string& text);

// Throws exactly what tokenize_caption throws, returns nothing.
void check_caption(const std::string& text);

}  // namespace hitmm
