#include "hitmm/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <signal.h>

#include <atomic>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "hitmm/core/errors.h"

namespace hitmm {
namespace {

std::string os_reason(int error_number) { return std::generic_category().message(error_number); }

[[noreturn]] void throw_io(const std::string& what, const std::string& path, int error_number) {
  throw IoError(what + " '" + path + "': " + os_reason(error_number));
}

std::string temp_path_for(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
         std::to_string(counter.fetch_add(1));
}

// Writes every byte, retrying on EINTR and partial writes; returns 0 or the errno of the failure.
int write_all(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<size_t>(n);
  }
  return 0;
}

// Writes, syncs and closes the temporary file; returns 0 or the errno of the first failure.
int fill_temp_file(int fd, const std::string& bytes) {
  int error_number = write_all(fd, bytes);
  if (error_number == 0 && ::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    error_number = errno;
  }
  if (::close(fd) != 0 && error_number == 0) error_number = errno;
  return error_number;
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& bytes) {
  if (path.empty()) throw IoError("cannot write a file with an empty path");
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
    throw IoError("cannot write '" + path + "': it exists and is not a regular file (a device, a FIFO or a "
                  "directory), which would be replaced");
  }
  const std::string temp = temp_path_for(path);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw_io("cannot write", path, errno);
  int error_number = fill_temp_file(fd, bytes);
  if (error_number == 0 && ::rename(temp.c_str(), path.c_str()) != 0) error_number = errno;
  if (error_number != 0) {
    ::unlink(temp.c_str());
    throw_io("cannot write", path, error_number);
  }
}

namespace {

// The writer's pid of a name "<target>.tmp.<pid>.<n>" that write_file_atomic makes, or -1.
long temp_file_writer(const std::string& name) {
  const size_t tag = name.rfind(".tmp.");
  if (tag == std::string::npos || tag == 0) return -1;
  const std::string rest = name.substr(tag + 5);
  const size_t dot = rest.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == rest.size()) return -1;
  const std::string pid = rest.substr(0, dot), n = rest.substr(dot + 1);
  if (pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos ||
      n.find_first_not_of("0123456789") != std::string::npos) {
    return -1;
  }
  return std::stol(pid);
}

bool process_runs(long pid) { return pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

}  // namespace

std::vector<std::string> remove_orphaned_temp_files(const std::string& dir) {
  std::vector<std::string> removed;
  std::error_code error;
  std::filesystem::directory_iterator it(dir, error), end;
  for (; !error && it != end; it.increment(error)) {
    std::error_code ignored;
    const long pid = temp_file_writer(it->path().filename().string());
    if (pid <= 0 || process_runs(pid) || !it->is_regular_file(ignored)) continue;
    if (std::filesystem::remove(it->path(), ignored)) removed.push_back(it->path().string());
  }
  return removed;
}

namespace {

std::string size_text(std::uint64_t bytes) {
  constexpr std::uint64_t mib = std::uint64_t{1} << 20;
  if (bytes >= mib && bytes % mib == 0) return std::to_string(bytes / mib) + " MiB";
  return std::to_string(bytes) + " bytes";
}

[[noreturn]] void throw_too_large(const std::string& path, std::uint64_t max_bytes) {
  throw FormatError("cannot read '" + path + "': the file is larger than the " + size_text(max_bytes) +
                    " this kind of file may have");
}

// Opens `path` for reading after the checks of read_file; the caller closes the descriptor.
int open_bounded(const std::string& path, std::uint64_t max_bytes, struct stat& info) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw_io("cannot read", path, errno);
  if (::fstat(fd, &info) != 0) {
    const int error_number = errno;
    ::close(fd);
    throw_io("cannot read", path, error_number);
  }
  if (S_ISDIR(info.st_mode)) {
    ::close(fd);
    throw_io("cannot read", path, EISDIR);
  }
  if (!S_ISREG(info.st_mode)) {
    ::close(fd);
    throw IoError("cannot read '" + path + "': not a regular file (a device, a FIFO or a socket)");
  }
  if (static_cast<std::uint64_t>(info.st_size) > max_bytes) {
    ::close(fd);
    throw_too_large(path, max_bytes);
  }
  return fd;
}

}  // namespace

void check_file_to_read(const std::string& path, std::uint64_t max_bytes) {
  struct stat info {};
  ::close(open_bounded(path, max_bytes, info));
}

std::string read_file(const std::string& path, std::uint64_t max_bytes) {
  struct stat info {};
  const int fd = open_bounded(path, max_bytes, info);
  std::string bytes;
  if (info.st_size > 0) bytes.reserve(static_cast<size_t>(info.st_size));
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error_number = errno;
      ::close(fd);
      throw_io("cannot read", path, error_number);
    }
    if (bytes.size() + static_cast<size_t>(n) > max_bytes) {  // a file that grew while read
      ::close(fd);
      throw_too_large(path, max_bytes);
    }
    bytes.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return bytes;
}

}  // namespace hitmm
