// UTF-8 decoding and validation: every text hitmm stores or writes (captions, an Interaction's
// text, JSON strings) must be well-formed UTF-8 (no overlong forms, no surrogates, <= U+10FFFF).
#pragma once
#include <cstddef>
#include <string>

namespace hitmm {

constexpr char32_t invalid_code_point = 0xFFFFFFFF;

// Decodes the code point starting at text[i] and advances i past it; invalid_code_point (i left
// unchanged) on malformed UTF-8.
char32_t decode_utf8(const std::string& text, std::size_t& i);
// Whether `text` is well-formed UTF-8.
bool is_valid_utf8(const std::string& text);
// The byte offset of the first malformed sequence, or std::string::npos.
std::size_t first_invalid_utf8(const std::string& text);

}  // namespace hitmm
