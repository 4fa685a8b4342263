// Atomic file output: the content goes to a temporary file beside the target, which is renamed
// over the target only once it is complete, so a failure never leaves a half-written file.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hitmm {

// Raises IoError naming the path when the directory is not writable, the write fails, or the path
// names something other than a regular file (/dev/full, a FIFO, a directory: never replaced).
void write_file_atomic(const std::string& path, const std::string& bytes);
// Removes the temporary files write_file_atomic left in `dir` when the process writing them died
// (killed mid-write): "<name>.tmp.<pid>.<n>" of a pid that no longer runs. Returns their paths.
std::vector<std::string> remove_orphaned_temp_files(const std::string& dir);
// Reads a whole regular file of at most max_bytes (a limit of hitmm/core/file_limits.h), refusing
// before reading: IoError naming the path when it cannot be opened or read or is not a regular
// file (a device, a FIFO, a directory); FormatError naming the path and the limit when larger.
std::string read_file(const std::string& path, std::uint64_t max_bytes);
// The checks of read_file without reading, for files another library opens (torch archives).
void check_file_to_read(const std::string& path, std::uint64_t max_bytes);

}  // namespace hitmm
