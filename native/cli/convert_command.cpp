// hitmm convert: a pair of BVH files of two people recorded together -> a 22-joint Interaction,
// written as JSON, one BVH per person and InterHuman-format .npy.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.h"
#include "hitmm/data/cmu_pair.h"
#include "hitmm/data/interhuman_files.h"
#include "hitmm/core/atomic_file.h"
#include "hitmm/core/file_limits.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/interaction_io.h"

namespace hitmm::cli {

namespace {

struct ConvertArgs {
  std::vector<std::string> bvh;
  std::string out;
  std::string name;
  std::string text;
  std::vector<std::string> captions;
  std::string split;
  CmuPairOptions options;
  bool keep_first_frame = false;
};

// Appends id to <root>/<split>.txt unless it is listed already.
void add_to_split(const std::string& root, const std::string& split, const std::string& id) {
  const auto path = (std::filesystem::path(root) / (split + ".txt")).string();
  std::string list = std::filesystem::exists(path) ? read_file(path, file_limits::text_list) : "";
  std::istringstream lines(list);
  for (std::string line; std::getline(lines, line);) {
    if (line == id) return;
  }
  if (!list.empty() && list.back() != '\n') list += '\n';
  write_file_atomic(path, list + id + "\n");
}

void run_convert(const ConvertArgs& args) {
  namespace fs = std::filesystem;
  CmuPairOptions options = args.options;
  options.skip_first_frame = !args.keep_first_frame;
  options.text = args.text.empty() ? "two people recorded together (" +
                                         fs::path(args.bvh[0]).stem().string() + ", " +
                                         fs::path(args.bvh[1]).stem().string() + ")"
                                   : args.text;
  Interaction interaction = import_cmu_pair(args.bvh[0], args.bvh[1], options);
  const std::string name =
      args.name.empty() ? fs::path(args.bvh[0]).stem().string() + "_" +
                              fs::path(args.bvh[1]).stem().string()
                        : args.name;
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec) throw IoError(args.out + ": cannot create the output directory (" + ec.message() + ")");
  const fs::path out(args.out);
  const auto json_path = (out / (name + ".json")).string();
  save_interaction_json(interaction, json_path);
  std::vector<std::string> written{json_path};
  for (int p = 0; p < n_persons; ++p) {
    const auto bvh_path = (out / (name + "_person" + std::to_string(p + 1) + ".bvh")).string();
    save_interaction_bvh(interaction, p, bvh_path);
    written.push_back(bvh_path);
  }
  write_interhuman_clip(args.out, name, interaction,
                       args.captions.empty() ? std::vector<std::string>{interaction.text} : args.captions);
  if (!args.split.empty()) {
    add_to_split(args.out, args.split, name);
    written.push_back((out / (args.split + ".txt")).string());
  }
  written.push_back((out / "motions_processed/person{1,2}" / (name + ".npy")).string());
  written.push_back((out / "annots" / (name + ".txt")).string());
  std::cout << "converted " << interaction.n_frames() << " frames at " << interaction.fps
            << " fps (" << interaction.n_frames() / interaction.fps << " s)\n";
  for (const auto& w : written) std::cout << "  wrote " << w << "\n";
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  auto* cmd = app.add_subcommand(
      "convert", "two BVH files of people recorded together (CMU skeleton) -> an Interaction");
  cmd->add_option("bvh", args->bvh, "the two BVH files: person 1, then person 2")
      ->required()
      ->expected(2)
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", args->out, "output directory")->required();
  cmd->add_option("--name", args->name, "base name of the outputs (default: from the inputs)");
  cmd->add_option("--text", args->text, "a description stored as the Interaction's text");
  cmd->add_option("--caption", args->captions,
                  "a caption for annots/<name>.txt (repeat for several; default: the text)");
  cmd->add_option("--split", args->split, "also list the clip in <out>/<split>.txt")
      ->check(CLI::IsMember({"train", "val", "test"}));
  cmd->add_option("--metres-per-unit", args->options.metres_per_unit,
                  "BVH units to metres (CMU cgspeed: 0.056444)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fps", args->options.fps, "output frame rate")->check(CLI::Range(1.0, 240.0));
  cmd->add_flag("--keep-first-frame", args->keep_first_frame,
                "keep frame 0 (CMU's converter adds a T-pose there, skipped by default)");
  cmd->callback([args] { run_guarded("convert", [&] { run_convert(*args); }); });
}

}  // namespace hitmm::cli
