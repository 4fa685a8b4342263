// hitmm export: an interaction on two rigged characters, written as FBX and/or binary glTF by
// Blender's own exporters. Blender runs headless with scripts/blender_export.py, which builds the
// two characters with the add-on (or takes two armatures from the user's .blend, auto-mapped),
// keys the interaction and exports atomically.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "blender_process.h"
#include "commands.h"
#include "hitmm/core/errors.h"
#include "hitmm/motion/interaction_io.h"

namespace hitmm::cli {

namespace {

namespace fs = std::filesystem;

// What the script prints before a message meant for the user (its errors and its summary).
constexpr const char* script_prefix = "hitmm export: ";
constexpr int script_user_error = 2;   // the script's exit code for a bad input

struct ExportArgs {
  std::string in;
  std::string fbx;
  std::string glb;
  std::string characters;
  std::string armatures;
  std::string blender;
};

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void expect_extension(const std::string& option, const std::string& path, const std::string& ext) {
  if (lower_extension(path) != ext) {
    throw InvalidArgument(option + " " + path + ": the extension must be " + ext);
  }
}

void expect_input(const std::string& option, const std::string& path, const std::string& ext) {
  expect_extension(option, path, ext);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw IoError(option + " " + path + ": no such file");
}

// An output's folder must exist already (nothing is created besides the file itself).
std::string output_path(const std::string& option, const std::string& path, const std::string& ext) {
  expect_extension(option, path, ext);
  const fs::path abs = fs::absolute(path);
  std::error_code ec;
  if (!fs::is_directory(abs.parent_path(), ec)) {
    throw IoError(option + " " + path + ": the folder " + abs.parent_path().string() + " does not exist");
  }
  if (fs::is_directory(abs, ec)) throw IoError(option + " " + path + ": is a folder");
  return abs.string();
}

std::vector<std::string> split_armatures(const std::string& list) {
  std::vector<std::string> names;
  std::istringstream in(list);
  for (std::string name; std::getline(in, name, ',');) names.push_back(name);
  if (names.size() != 2 || names[0].empty() || names[1].empty() || names[0] == names[1]) {
    throw InvalidArgument("--armatures " + list +
                          ": give two different armature names separated by a comma (person 1, person 2)");
  }
  return names;
}

// The lines the script meant for the user, without the prefix.
std::vector<std::string> script_messages(const std::string& log) {
  std::vector<std::string> out;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(script_prefix, 0) == 0) out.push_back(line.substr(std::string(script_prefix).size()));
  }
  return out;
}

std::string last_lines(const std::string& log, size_t n) {
  std::vector<std::string> lines;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string out;
  for (size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i) out += "  " + lines[i] + "\n";
  return out;
}

void run_export(const ExportArgs& a) {
  expect_input("--in", a.in, ".json");
  load_interaction_json(a.in);  // a malformed interaction is reported here, before Blender starts
  if (a.fbx.empty() && a.glb.empty()) throw InvalidArgument("give --fbx OUT.fbx and/or --glb OUT.glb");
  std::vector<std::string> args{"--interaction", fs::absolute(a.in).string()};
  if (!a.fbx.empty()) args.insert(args.end(), {"--fbx", output_path("--fbx", a.fbx, ".fbx")});
  if (!a.glb.empty()) args.insert(args.end(), {"--glb", output_path("--glb", a.glb, ".glb")});
  if (!a.characters.empty()) {
    expect_input("--characters", a.characters, ".blend");
    args.insert(args.end(), {"--characters", fs::absolute(a.characters).string()});
  }
  if (!a.armatures.empty()) {
    if (a.characters.empty()) throw InvalidArgument("--armatures names armatures of --characters FILE.blend; give that too");
    const auto names = split_armatures(a.armatures);
    args.insert(args.end(), {"--armatures", names[0], names[1]});
  }
  const std::string python_dir = HITMM_PYTHON_PACKAGE_DIR;
  if (python_dir.empty()) {
    throw InvalidArgument("this hitmm was built without its Python module (HITMM_BUILD_PYTHON=OFF), "
                          "which Blender needs for the export: reconfigure with -DHITMM_BUILD_PYTHON=ON");
  }
  const std::string blender = find_blender(a.blender);
  const BlenderRun run = run_blender_script(blender, HITMM_EXPORT_SCRIPT, args, python_dir);
  const auto messages = script_messages(run.log);
  if (run.exit_code == 0) {
    for (const auto& m : messages) std::cout << m << "\n";
    return;
  }
  if (run.exit_code == script_user_error && !messages.empty()) {
    std::string text;
    for (const auto& m : messages) text += (text.empty() ? "" : "\n") + m;
    throw InvalidArgument(text);
  }
  throw std::runtime_error(blender + " exited with status " + std::to_string(run.exit_code) +
                           "; the end of its output:\n" + last_lines(run.log, 25));
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand(
      "export", "an interaction on two rigged characters -> FBX and/or glTF (.glb), through Blender");
  cmd->add_option("--in", args->in, "the interaction (.json, as hitmm generate writes it)")->required();
  cmd->add_option("--fbx", args->fbx, "write this .fbx");
  cmd->add_option("--glb", args->glb, "write this .glb (binary glTF 2.0)");
  cmd->add_option("--characters", args->characters,
                  "a .blend holding two armatures to animate instead of the built characters");
  cmd->add_option("--armatures", args->armatures,
                  "the armatures of --characters for person 1 and person 2: NAME1,NAME2 "
                  "(default: the first two, by name)");
  cmd->add_option("--blender", args->blender, "the Blender executable (default: blender on PATH)");
  cmd->callback([args] { run_guarded("export", [&] { run_export(*args); }); });
}

}  // namespace hitmm::cli
