// File helpers private to the text layer (it does not link the motion layer's io).
#pragma once
#include <string>

namespace hitmm::text_detail {

// The whole file; IoError naming the path when it cannot be opened or read.
std::string read_text_file(const std::string& path);

// Writes `bytes` to a temporary file beside `path`, then renames it over `path`, so a reader
// never sees a half-written file; IoError naming the path on failure (the temporary is removed).
void write_text_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace hitmm::text_detail
