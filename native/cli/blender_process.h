// Running Blender headless from the hitmm command: finding the executable and running a Python
// script in it with its output kept in a log file.
#pragma once
#include <string>
#include <vector>

namespace hitmm::cli {

// The Blender to run: `given` when not empty (it must be an executable file), else `blender` on
// PATH. InvalidArgument saying how to install Blender or name it when there is none.
std::string find_blender(const std::string& given);

struct BlenderRun {
  int exit_code = 0;     // Blender's exit status (128 + N when killed by signal N)
  std::string log;       // everything it printed (stdout and stderr)
};

// blender -b --factory-startup --python-exit-code 1 --python SCRIPT -- ARGS..., with `pythonpath`
// put first on PYTHONPATH. IoError when it cannot be started.
BlenderRun run_blender_script(const std::string& blender, const std::string& script,
                              const std::vector<std::string>& args, const std::string& pythonpath);

}  // namespace hitmm::cli
