// hitmm info: what a model folder makes (frame rate, shortest and longest interaction), for a
// program driving the command (the Blender add-on out of process) and for a curious user.
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "hitmm/sample/model_dir.h"
#include "hitmm/sample/pipeline.h"

namespace hitmm::cli {

void add_info_command(CLI::App& app) {
  auto model = std::make_shared<std::string>();
  auto as_json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("info", "what a model folder makes: frame rate, shortest and longest interaction");
  cmd->add_option("--model", *model, "a model folder (default: the bundled model)");
  cmd->add_flag("--json", *as_json, "one JSON object on stdout: model_dir, fps, min_frames, max_frames, frames_per_token");
  cmd->callback([model, as_json] {
    run_guarded("info", [&] {
      const auto pipeline = Pipeline::load(*model);
      const nlohmann::json j = {{"model_dir", pipeline.model().dir}, {"fps", pipeline.fps()},
                                {"min_frames", pipeline.min_frames()}, {"max_frames", pipeline.max_frames()},
                                {"frames_per_token", pipeline.frames_per_token()}};
      if (*as_json) {
        std::cout << j.dump() << "\n";
        return;
      }
      std::cout << "model " << pipeline.model().dir << "\n"
                << "  " << pipeline.fps() << " fps; interactions of " << pipeline.min_frames() << " to "
                << pipeline.max_frames() << " frames (" << pipeline.min_frames() / pipeline.fps() << " to "
                << pipeline.max_frames() / pipeline.fps() << " s); " << pipeline.frames_per_token()
                << " frames per token\n";
    });
  });
}

}  // namespace hitmm::cli
