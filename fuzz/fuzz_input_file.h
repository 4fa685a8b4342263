// For fuzz targets whose reader takes a path: the input bytes written to a file of this process.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace hitmm::fuzz {

// Writes data to path; false when the file cannot be written (the run then skips the input).
inline bool write_input(const std::string& path, const uint8_t* data, size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool written = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && written;
}

}  // namespace hitmm::fuzz
