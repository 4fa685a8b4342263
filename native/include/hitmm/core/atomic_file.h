// Atomic file output: the content goes to a temporary file beside the target, which is renamed
// over the target only once it is complete, so a failure never leaves a half-written file.
#pragma once
#include <string>

namespace hitmm {

// Raises IoError naming the path when the directory is not writable or the write fails.
void write_file_atomic(const std::string& path, const std::string& bytes);
// Reads a whole file; IoError naming the path if it cannot be opened or read.
std::string read_file(const std::string& path);

}  // namespace hitmm
