#include "hitmm/core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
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

std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw_io("cannot read", path, errno);
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    ::close(fd);
    throw_io("cannot read", path, EISDIR);
  }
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
    bytes.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return bytes;
}

}  // namespace hitmm
