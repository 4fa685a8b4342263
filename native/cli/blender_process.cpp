#include "blender_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"

extern char** environ;

namespace hitmm::cli {

namespace fs = std::filesystem;

namespace {

bool is_executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// The environment of this process with PYTHONPATH=<first>[:<old PYTHONPATH>].
std::vector<std::string> environment_with_pythonpath(const std::string& first) {
  std::vector<std::string> env;
  std::string old;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "PYTHONPATH=", 11) == 0) {
      old = *e + 11;
    } else {
      env.emplace_back(*e);
    }
  }
  env.push_back("PYTHONPATH=" + first + (old.empty() ? "" : ":" + old));
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

}  // namespace

std::string find_blender(const std::string& given) {
  if (!given.empty()) {
    if (!is_executable_file(given)) {
      throw InvalidArgument("--blender " + given + ": not an executable file (give the path of Blender 3.4 or later)");
    }
    return given;
  }
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "blender";
    if (is_executable_file(candidate)) return candidate.string();
  }
  throw InvalidArgument(
      "Blender was not found on PATH: install Blender 3.4 or later (Debian: apt-get install blender) "
      "or give its executable with --blender PATH");
}

BlenderRun run_blender_script(const std::string& blender, const std::string& script,
                              const std::vector<std::string>& args, const std::string& pythonpath) {
  std::string log_path = (fs::temp_directory_path() / "hitmm_blender_XXXXXX").string();
  std::vector<char> log_buf(log_path.begin(), log_path.end());
  log_buf.push_back('\0');
  const int log_fd = ::mkstemp(log_buf.data());
  if (log_fd < 0) throw IoError(log_path + ": cannot create Blender's log file (" + std::strerror(errno) + ")");
  const std::string log_name(log_buf.data());

  std::vector<std::string> argv_s{blender, "-b", "--factory-startup", "--python-exit-code", "1",
                                  "--python", script, "--"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<std::string> env_s = environment_with_pythonpath(pythonpath);
  auto argv = pointers(argv_s);
  auto envp = pointers(env_s);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = 0;
  const int err = ::posix_spawn(&pid, blender.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(log_fd);
  if (err != 0) {
    ::unlink(log_name.c_str());
    throw IoError(blender + ": cannot be started (" + std::strerror(err) + ")");
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  BlenderRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.log = read_file(log_name, file_limits::text_list);
  ::unlink(log_name.c_str());
  return run;
}

}  // namespace hitmm::cli
